/* Helpers of the texture cases: test images, a perspective floor and a screen quad.
 * Colours come out of the default GL_MODULATE environment with a white vertex colour. */
#ifndef SOFTGL_CONFORMANCE_TEX_UTIL_H
#define SOFTGL_CONFORMANCE_TEX_UTIL_H

#include <GL/gl.h>
/* after gl.h, which Mesa's glext.h needs first */
#include <GL/glext.h>
#include <stdio.h>
#include <string.h>

#include "case.h"

/* An n x n RGBA8 checkerboard of `cells` x `cells` squares, colours a and b. */
static inline void tex_checker(GLubyte* out, int n, int cells, const GLubyte a[4],
                               const GLubyte b[4]) {
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const GLubyte* c = (((i * cells / n) + (j * cells / n)) & 1) ? b : a;
      memcpy(out + 4 * (j * n + i), c, 4);
    }
}

/* An n x n RGBA8 image with a smooth gradient: R = i, G = j, B = i ^ j (scaled), A = 255. */
static inline void tex_gradient(GLubyte* out, int n) {
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      GLubyte* t = out + 4 * (j * n + i);
      t[0] = (GLubyte)(i * 255 / (n > 1 ? n - 1 : 1));
      t[1] = (GLubyte)(j * 255 / (n > 1 ? n - 1 : 1));
      t[2] = (GLubyte)(((i ^ j) * 255) / (n > 1 ? 2 * n - 1 : 1));
      t[3] = 255;
    }
}

/* Uploads a checkerboard mipmap of GL_TEXTURE_2D from size n down to 1x1, each level a
 * different pair of colours so the selected level is visible. */
static inline void tex_level_colours(int n) {
  static const GLubyte pal[12][4] = {{255, 0, 0, 255},   {255, 255, 255, 255}, {0, 200, 0, 255},
                                     {0, 0, 0, 255},     {0, 0, 255, 255},     {255, 255, 0, 255},
                                     {255, 0, 255, 255}, {0, 255, 255, 255},   {128, 128, 128, 255},
                                     {255, 128, 0, 255}, {64, 0, 128, 255},    {0, 128, 64, 255}};
  static GLubyte img[256 * 256 * 4];
  int level = 0;
  for (int s = n; s >= 1; s /= 2, ++level) {
    tex_checker(img, s, s >= 8 ? 8 : s, pal[level % 12], pal[(level + 5) % 12]);
    glTexImage2D(GL_TEXTURE_2D, level, GL_RGBA, s, s, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
  }
}

/* A floor plane receding from the viewer in perspective, texcoords repeating `reps` times.
 * Fills the lower part of the viewport; the current texture state applies. */
static inline void tex_floor(float reps) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-1, 1, -0.75, 0.75, 1, 60);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glColor4f(1, 1, 1, 1);
  glBegin(GL_QUADS);
  glTexCoord2f(0, 0);
  glVertex3f(-8, -1, -1.2f);
  glTexCoord2f(reps, 0);
  glVertex3f(8, -1, -1.2f);
  glTexCoord2f(reps, reps * 4);
  glVertex3f(8, -1, -60);
  glTexCoord2f(0, reps * 4);
  glVertex3f(-8, -1, -60);
  glEnd();
}

/* A quad over window pixels [x0,x1] x [y0,y1] (pixel projection) with texcoords
 * (s0,t0)-(s1,t1). */
static inline void tex_quad(float x0, float y0, float x1, float y1, float s0, float t0, float s1,
                            float t1) {
  glColor4f(1, 1, 1, 1);
  glBegin(GL_QUADS);
  glTexCoord2f(s0, t0);
  glVertex2f(x0, y0);
  glTexCoord2f(s1, t0);
  glVertex2f(x1, y0);
  glTexCoord2f(s1, t1);
  glVertex2f(x1, y1);
  glTexCoord2f(s0, t1);
  glVertex2f(x0, y1);
  glEnd();
}

/* Nearest filtering and the given wrap mode on the bound GL_TEXTURE_2D. */
static inline void tex_params(GLenum min, GLenum mag, GLenum wrap) {
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, (GLint)min);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, (GLint)mag);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, (GLint)wrap);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, (GLint)wrap);
}

/* A quad over window pixels [x0,x1] x [y0,y1] with s, t from 0 to 1 and r going from r0 on
 * the left edge to r1 on the right (3D textures, depth comparisons). */
static inline void tex_quad_r(float x0, float y0, float x1, float y1, float r0, float r1) {
  glColor4f(1, 1, 1, 1);
  glBegin(GL_QUADS);
  glTexCoord3f(0, 0, r0);
  glVertex2f(x0, y0);
  glTexCoord3f(1, 0, r1);
  glVertex2f(x1, y0);
  glTexCoord3f(1, 1, r1);
  glVertex2f(x1, y1);
  glTexCoord3f(0, 1, r0);
  glVertex2f(x0, y1);
  glEnd();
}

/* Uploads a 4x4 GL_RGBA image from `src` as `format`/`type`, logs the error, draws it NEAREST
 * in 16x16 cell k (four cells a row) and logs the stored texels as RGBA bytes. */
static inline void tex_upload_cell(int k, GLenum format, GLenum type, const void* src) {
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, format, type, src);
  log_error("upload");
  tex_params(GL_NEAREST, GL_NEAREST, GL_REPEAT);
  const float x = 16.0f * (float)(k % 4), y = 16.0f * (float)(k / 4);
  tex_quad(x, y, x + 16, y + 16, 0, 0, 1, 1);
  GLubyte back[64];
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, back);
  log_bytes("texels", 64, back);
}

/* The floor cases' stage: a w x h context cleared to dark grey, the level-coloured 64x64
 * mipmap bound with `min` minification and LINEAR magnification, GL_TEXTURE_2D on. */
static inline void tex_mip_floor_stage(int argc, char** argv, int w, int h, GLenum min) {
  case_init(argc, argv, w, h);
  glClearColor(0.1f, 0.1f, 0.1f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  tex_level_colours(64);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, (GLint)min);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glEnable(GL_TEXTURE_2D);
}

/* Clears to dark grey and sets the pixel projection. */
static inline void tex_stage(void) {
  glClearColor(0.1f, 0.1f, 0.1f, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  case_pixel_projection();
}

/* The floor case: a level-coloured checker mipmap minified with `min`. */
static inline int tex_floor_case(int argc, char** argv, GLenum min) {
  tex_mip_floor_stage(argc, argv, 128, 96, min);
  tex_floor(6);
  log_error("after drawing");
  GLint v;
  glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, &v);
  log_int("GL_TEXTURE_MIN_FILTER", v);
  return case_finish();
}

/* The wrap case: a 4x4 gradient over texcoords -1.25..2.25 with border colour
 * (0.9, 0.2, 0.6, 1), wrap mode `wrap` on s and t, filter `filter`. */
static inline int tex_wrap_case(int argc, char** argv, GLenum wrap, GLenum filter) {
  case_init(argc, argv, 96, 96);
  tex_stage();
  GLubyte img[4 * 4 * 4];
  tex_gradient(img, 4);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
  tex_params(filter, filter, wrap);
  const GLfloat border[4] = {0.9f, 0.2f, 0.6f, 1.0f};
  glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
  log_error("after glTexParameter");
  glEnable(GL_TEXTURE_2D);
  tex_quad(0, 0, 96, 96, -1.25f, -1.25f, 2.25f, 2.25f);
  GLint v;
  glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, &v);
  log_int("GL_TEXTURE_WRAP_S", v);
  GLfloat got[4];
  glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, got);
  log_floats("GL_TEXTURE_BORDER_COLOR", 4, got);
  return case_finish();
}

/* The formats case: for each internal format, an 8x8 image (R = i, G = j, B = i ^ j,
 * A = i + j ramps; `type` GL_UNSIGNED_BYTE RGBA source) drawn NEAREST in a 16x16 cell, four
 * cells a row; the queried GL_TEXTURE_INTERNAL_FORMAT is logged. Alpha reaches the image
 * through the default GL_MODULATE, so every component the store keeps is visible. */
static inline int tex_formats_case(int argc, char** argv, const GLenum* formats, int n) {
  case_init(argc, argv, 64, 16 * ((n + 3) / 4));
  tex_stage();
  GLubyte img[8 * 8 * 4];
  tex_gradient(img, 8);
  for (int j = 0; j < 8; ++j)
    for (int i = 0; i < 8; ++i) img[4 * (j * 8 + i) + 3] = (GLubyte)(255 - (i + j) * 17);
  glEnable(GL_TEXTURE_2D);
  for (int k = 0; k < n; ++k) {
    glTexImage2D(GL_TEXTURE_2D, 0, (GLint)formats[k], 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    tex_params(GL_NEAREST, GL_NEAREST, GL_REPEAT);
    GLint f;
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT, &f);
    log_int("GL_TEXTURE_INTERNAL_FORMAT", f);
    const float x = 16.0f * (float)(k % 4), y = 16.0f * (float)(k / 4);
    tex_quad(x, y, x + 16, y + 16, 0, 0, 1, 1);
  }
  log_error("after drawing");
  return case_finish();
}

/* The magnification case: an 8x8 gradient stretched over a quad rotated by 20 degrees, so
 * texel edges cross pixels at every angle, magnified with `mag` (GL 1.5 3.8.9). */
static inline int tex_mag_case(int argc, char** argv, GLenum mag) {
  case_init(argc, argv, 96, 96);
  tex_stage();
  GLubyte img[8 * 8 * 4];
  tex_gradient(img, 8);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
  tex_params(mag == GL_NEAREST ? GL_LINEAR : GL_NEAREST, mag, GL_REPEAT);
  glEnable(GL_TEXTURE_2D);
  glTranslatef(48, 48, 0);
  glRotatef(20, 0, 0, 1);
  tex_quad(-36, -36, 36, 36, 0, 0, 1, 1);
  GLint v;
  glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, &v);
  log_int("GL_TEXTURE_MAG_FILTER", v);
  return case_finish();
}

/* The glGetTexImage readback cases' texture: a 4 x 2 GL_RGBA8 image whose bytes include 0, 255,
 * 0xF9 (whose 32-bit replication float arithmetic misses) and values between, uploaded with
 * byte alignment for unpack and pack. */
static inline void tex_readback_upload(void) {
  static const GLubyte src[32] = {0xF9, 0x00, 0xFF, 0x80, 0x7F, 0x01, 0xFE, 0x40, 0x12, 0x34, 0x56,
                                  0x78, 0x9A, 0xBC, 0xDE, 0xF0, 0x03, 0x3F, 0xC1, 0x0F, 0xAA, 0x55,
                                  0xE7, 0x18, 0x08, 0x10, 0x20, 0xC0, 0xFF, 0xFF, 0xFF, 0xFF};
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 4, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, src);
  log_error("upload");
}

/* Logs n (at most 48) elements of `bytes` (1, 2 or 4) bytes each as hexadecimal, so that no
 * wide integer is compared with the log tolerance. */
static inline void tex_log_hex(const char* name, int n, int bytes, const void* p) {
  char line[48 * 9 + 1];
  int at = 0;
  for (int i = 0; i < n && at < (int)sizeof line - 10; ++i) {
    unsigned v = 0;
    if (bytes == 1) v = ((const GLubyte*)p)[i];
    if (bytes == 2) v = ((const GLushort*)p)[i];
    if (bytes == 4) v = ((const GLuint*)p)[i];
    at += snprintf(line + at, sizeof line - (size_t)at, " %0*x", 2 * bytes, v);
  }
  log_str(name, line);
}

#endif
