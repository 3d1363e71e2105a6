/* glClearStencil with glStencilMask: only the write-mask bits are cleared; the scissor
 * limits the clear; values read back. */
#include "case.h"

int main(int argc, char** argv) {
  case_init_ext(argc, argv, 32, 32, OSMESA_RGBA, GL_UNSIGNED_BYTE, 24, 8, 0);
  GLint bits;
  glGetIntegerv(GL_STENCIL_BITS, &bits);
  log_int("GL_STENCIL_BITS", bits);
  glClearStencil(0xAC);
  glClear(GL_STENCIL_BUFFER_BIT);
  glStencilMask(0x0F);
  glClearStencil(0x53);
  glEnable(GL_SCISSOR_TEST);
  glScissor(0, 0, 16, 32);
  glClear(GL_STENCIL_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);
  GLubyte s[2];
  glReadPixels(4, 4, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &s[0]);
  glReadPixels(20, 4, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &s[1]);
  log_bytes("stencil inside, outside the scissor", 2, s);
  GLint v;
  glGetIntegerv(GL_STENCIL_WRITEMASK, &v);
  log_int("GL_STENCIL_WRITEMASK", v);
  glGetIntegerv(GL_STENCIL_CLEAR_VALUE, &v);
  log_int("GL_STENCIL_CLEAR_VALUE", v);
  /* show: EQUAL 0xA3 in green, else red */
  glStencilMask(0xFF);
  glEnable(GL_STENCIL_TEST);
  case_pixel_projection();
  glStencilFunc(GL_EQUAL, 0xA3, 0xFF);
  glColor3f(0, 1, 0);
  glRectf(0, 0, 32, 32);
  glStencilFunc(GL_NOTEQUAL, 0xA3, 0xFF);
  glColor3f(1, 0, 0);
  glRectf(0, 0, 32, 32);
  return case_finish();
}
