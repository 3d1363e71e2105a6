/* Helpers of the GLU mipmap cases: deterministic test images of any type and a log of every
 * level of a texture (its size and its glGetTexImage bytes as RGBA8). */
#ifndef SOFTGL_CONFORMANCE_MIP_UTIL_H
#define SOFTGL_CONFORMANCE_MIP_UTIL_H

#include <GL/gl.h>
#include <GL/glu.h>
/* after gl.h, which Mesa's glext.h needs first */
#include <GL/glext.h>

#include "case.h"

/* n bytes of a fixed pseudo-random pattern (an LCG), so every element has a different value. */
static inline void mip_pattern(GLubyte* out, int n, unsigned seed) {
  for (int i = 0; i < n; ++i) {
    seed = seed * 1103515245u + 12345u;
    out[i] = (GLubyte)(seed >> 16);
  }
}

/* Logs every defined level of `target` from level 0 on, read back as format/type with
 * `bytes` bytes a pixel. */
static inline void mip_log_levels_as(GLenum target, GLenum format, GLenum type, int bytes) {
  static GLubyte img[64 * 64 * 16];
  for (int level = 0; level < 12; ++level) {
    GLint wh[2] = {0, 0};
    glGetTexLevelParameteriv(target, level, GL_TEXTURE_WIDTH, &wh[0]);
    glGetTexLevelParameteriv(target, level, GL_TEXTURE_HEIGHT, &wh[1]);
    if (wh[0] == 0) break;
    log_ints("level size", 2, wh);
    if (wh[0] * wh[1] > 64 * 64) continue;
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glGetTexImage(target, level, format, type, img);
    log_bytes("level", wh[0] * wh[1] * bytes, img);
  }
  log_error("after glGetTexImage");
}

static inline void mip_log_levels(GLenum target) {
  mip_log_levels_as(target, GL_RGBA, GL_UNSIGNED_BYTE, 4);
}

/* A fresh 2D texture object, built by gluBuild2DMipmaps from w x h pixels of format/type
 * (the pattern bytes reinterpreted as that type), and the log of its levels read back in
 * format/type when `same` (`pixel` bytes a pixel), else as RGBA8. */
static inline void mip_build_2d_as(const char* what, GLint internal, int w, int h, GLenum format,
                                   GLenum type, int bytes, unsigned seed, int same, int pixel) {
  static GLubyte data[64 * 64 * 16];
  mip_pattern(data, bytes, seed);
  if (type == GL_FLOAT) { /* keep floats finite and in [0, 1] */
    GLfloat* f = (GLfloat*)data;
    for (int i = 0; i < bytes / 4; ++i) f[i] = (float)data[i * 4] / 255.0f * 1.25f - 0.1f;
  }
  GLuint tex;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  log_str("build", what);
  log_int("gluBuild2DMipmaps",
          gluBuild2DMipmaps(GL_TEXTURE_2D, internal, w, h, format, type, data));
  if (same)
    mip_log_levels_as(GL_TEXTURE_2D, format, type, pixel);
  else
    mip_log_levels(GL_TEXTURE_2D);
  glDeleteTextures(1, &tex);
}

static inline void mip_build_2d(const char* what, GLint internal, int w, int h, GLenum format,
                                GLenum type, int bytes, unsigned seed) {
  mip_build_2d_as(what, internal, w, h, format, type, bytes, seed, 0, 4);
}

/* Logs every defined level of the bound 3D texture (size and RGBA8 bytes, or format/type with
 * `bytes` a pixel). */
static inline void mip_log_levels_3d_as(GLenum format, GLenum type, int bytes) {
  static GLubyte img[16 * 16 * 16 * 16];
  for (int level = 0; level < 12; ++level) {
    GLint whd[3] = {0, 0, 0};
    glGetTexLevelParameteriv(GL_TEXTURE_3D, level, GL_TEXTURE_WIDTH, &whd[0]);
    glGetTexLevelParameteriv(GL_TEXTURE_3D, level, GL_TEXTURE_HEIGHT, &whd[1]);
    glGetTexLevelParameteriv(GL_TEXTURE_3D, level, GL_TEXTURE_DEPTH, &whd[2]);
    if (whd[0] == 0) break;
    log_ints("level size", 3, whd);
    if (whd[0] * whd[1] * whd[2] > 16 * 16 * 16) continue;
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glGetTexImage(GL_TEXTURE_3D, level, format, type, img);
    log_bytes("level", whd[0] * whd[1] * whd[2] * bytes, img);
  }
  log_error("after glGetTexImage");
}

/* A fresh 3D texture built by gluBuild3DMipmaps from w x h x d pixels of format/type (`bytes`
 * bytes of pattern), its levels logged as format/type when `same` (`pixel` bytes a pixel),
 * else as RGBA8. */
static inline void mip_build_3d_as(const char* what, GLint internal, int w, int h, int d,
                                   GLenum format, GLenum type, int bytes, unsigned seed, int same,
                                   int pixel) {
  static GLubyte data[16 * 16 * 16 * 16];
  mip_pattern(data, bytes, seed);
  GLuint tex;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_3D, tex);
  log_str("build", what);
  log_int("gluBuild3DMipmaps",
          gluBuild3DMipmaps(GL_TEXTURE_3D, internal, w, h, d, format, type, data));
  if (same)
    mip_log_levels_3d_as(format, type, pixel);
  else
    mip_log_levels_3d_as(GL_RGBA, GL_UNSIGNED_BYTE, 4);
  glDeleteTextures(1, &tex);
}

#endif
