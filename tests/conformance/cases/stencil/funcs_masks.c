/* The eight stencil functions with a value mask and a write mask; GL_STENCIL_REF clamping. */
#include "case.h"

int main(int argc, char** argv) {
  static const GLenum funcs[8] = {GL_NEVER,   GL_LESS,     GL_EQUAL,  GL_LEQUAL,
                                  GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS};
  case_init_ext(argc, argv, 128, 64, OSMESA_RGBA, GL_UNSIGNED_BYTE, 0, 8, 0);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  glEnable(GL_STENCIL_TEST);
  /* stencil rows: value 0x10 * row band (4 bands of 16 pixels) */
  glStencilOp(GL_REPLACE, GL_REPLACE, GL_REPLACE);
  for (int b = 0; b < 4; ++b) {
    glStencilFunc(GL_ALWAYS, 0x31 * b, 0xFF);
    glRectf(0, (float)b * 16, 128, (float)b * 16 + 16);
  }
  /* compare against ref 0x62 through mask 0xF0 (so 0x60 vs band & 0xF0) */
  glStencilOp(GL_KEEP, GL_KEEP, GL_INVERT);
  glStencilMask(0x0F);
  for (int i = 0; i < 8; ++i) {
    glStencilFunc(funcs[i], 0x62, 0xF0);
    glColor3f(0.2f + 0.1f * (float)i, 0.9f - 0.1f * (float)i, 0.5f);
    glRectf((float)i * 16 + 2, 0, (float)i * 16 + 14, 64);
  }
  glStencilMask(0xFF);
  GLubyte s[4 * 8];
  for (int b = 0; b < 4; ++b)
    for (int i = 0; i < 8; ++i)
      glReadPixels(i * 16 + 8, b * 16 + 8, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &s[b * 8 + i]);
  for (int b = 0; b < 4; ++b) log_bytes("band stencil", 8, s + b * 8);
  GLint v;
  glStencilFunc(GL_LESS, 1000, 0x0F);
  glGetIntegerv(GL_STENCIL_REF, &v);
  log_int("GL_STENCIL_REF after 1000", v);
  glStencilFunc(GL_LESS, -5, 0x0F);
  glGetIntegerv(GL_STENCIL_REF, &v);
  log_int("GL_STENCIL_REF after -5", v);
  glGetIntegerv(GL_STENCIL_VALUE_MASK, &v);
  log_int("GL_STENCIL_VALUE_MASK", v);
  glStencilFunc(GL_KEEP, 0, 0);
  log_error("glStencilFunc(GL_KEEP)");
  return case_finish();
}
