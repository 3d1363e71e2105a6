/* Helpers of the texture/color_index_* cases: GL_COLOR_INDEX texture images in an RGBA context
 * become RGBA through the GL_PIXEL_MAP_I_TO_R/G/B/A tables (GL 1.5 §3.8.1, §3.6.5). */
#ifndef SOFTGL_CONFORMANCE_COLOR_INDEX_UTIL_H
#define SOFTGL_CONFORMANCE_COLOR_INDEX_UTIL_H

#include "tex_util.h"

/* I_TO_R a rising ramp of nr entries, I_TO_G a falling ramp of ng, I_TO_B a pattern of sevenths
 * of nb, I_TO_A a ramp from 0.2 to 1 of na (each size a power of two, at most 256). No entry
 * times 255 lies near a half level, so that the stored bytes do not depend on how a product is
 * rounded. */
static inline void ci_maps(int nr, int ng, int nb, int na) {
  GLfloat m[256];
  for (int i = 0; i < nr; ++i) m[i] = nr > 1 ? (GLfloat)i / (GLfloat)(nr - 1) : 0.4f;
  glPixelMapfv(GL_PIXEL_MAP_I_TO_R, nr, m);
  for (int i = 0; i < ng; ++i) m[i] = ng > 1 ? (GLfloat)(ng - 1 - i) / (GLfloat)(ng - 1) : 0.25f;
  glPixelMapfv(GL_PIXEL_MAP_I_TO_G, ng, m);
  for (int i = 0; i < nb; ++i) m[i] = (GLfloat)((i * 5) % 7) / 7.0f;
  glPixelMapfv(GL_PIXEL_MAP_I_TO_B, nb, m);
  for (int i = 0; i < na; ++i) m[i] = na > 1 ? 0.2f + 0.8f * (GLfloat)i / (GLfloat)(na - 1) : 1;
  glPixelMapfv(GL_PIXEL_MAP_I_TO_A, na, m);
  log_error("glPixelMapfv I_TO_*");
}

/* Logs the stored texels of level 0 of `target` (n texels) as RGBA bytes. */
static inline void ci_log_texels(const char* name, GLenum target, int n) {
  GLubyte back[4 * 64];
  memset(back, 0xCD, sizeof back);
  glGetTexImage(target, 0, GL_RGBA, GL_UNSIGNED_BYTE, back);
  log_bytes(name, 4 * n, back);
}

/* Draws the bound GL_TEXTURE_2D (NEAREST) over 16x16 cell k, four cells a row. */
static inline void ci_draw_cell(int k) {
  tex_params(GL_NEAREST, GL_NEAREST, GL_REPEAT);
  glEnable(GL_TEXTURE_2D);
  const float x = 16.0f * (float)(k % 4), y = 16.0f * (float)(k / 4);
  tex_quad(x, y, x + 16, y + 16, 0, 0, 1, 1);
  glDisable(GL_TEXTURE_2D);
}

/* glTexImage2D of a w x h GL_COLOR_INDEX image of `type`; logs the error and the stored texels
 * and draws it in cell k (none when k < 0). */
static inline void ci_image_2d(int k, const char* name, GLenum internal, int w, int h, GLenum type,
                               const void* data) {
  glTexImage2D(GL_TEXTURE_2D, 0, (GLint)internal, w, h, 0, GL_COLOR_INDEX, type, data);
  log_error(name);
  ci_log_texels(name, GL_TEXTURE_2D, w * h);
  if (k >= 0) ci_draw_cell(k);
}

/* The bitmap cases' stage: a w x h context, the two-entry I_TO_* maps (index 0 and 1); returns
 * 32 bytes of bit patterns. */
static inline const GLubyte* ci_bitmap_start(int argc, char** argv, int w, int h) {
  static const GLubyte bits[32] = {0xF0, 0x0F, 0xAA, 0x55, 0xFF, 0x00, 0x81, 0x42, 0x24, 0x18, 0xC3,
                                   0x3C, 0xE7, 0x7E, 0x99, 0x66, 0x12, 0x34, 0x56, 0x78, 0x9A, 0xBC,
                                   0xDE, 0xF0, 0x0F, 0xED, 0xCB, 0xA9, 0x87, 0x65, 0x43, 0x21};
  case_init(argc, argv, w, h);
  tex_stage();
  ci_maps(2, 2, 2, 2);
  return bits;
}

/* The sub-image and error cases' data: an RGBA8 ramp of 16 texels and 16 unsigned short indices. */
static inline void ci_test_data(GLubyte base[64], GLushort idx[16]) {
  for (int i = 0; i < 4 * 16; ++i) base[i] = (GLubyte)(i * 5);
  for (int i = 0; i < 16; ++i) idx[i] = (GLushort)(i * 3 + 1);
}

#endif
