/* glCopyPixels GL_STENCIL, overlapping and not, read back as stencil indices (index shift,
 * offset and the write mask are in copy_stencil_transfer). */
#include "case.h"

int main(int argc, char** argv) {
  case_init_ext(argc, argv, 16, 8, OSMESA_RGBA, GL_UNSIGNED_BYTE, 24, 8, 0);
  case_pixel_projection();
  glClearStencil(0);
  glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  GLubyte s[8];
  for (int i = 0; i < 8; ++i) s[i] = (GLubyte)(i * 17 + 1);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glRasterPos2i(0, 0);
  glDrawPixels(8, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, s);
  glRasterPos2i(2, 0);
  glCopyPixels(0, 0, 8, 1, GL_STENCIL);
  glRasterPos2i(3, 1);
  glCopyPixels(0, 0, 8, 1, GL_STENCIL);
  glRasterPos2i(0, 2);
  glCopyPixels(1, 0, 8, 2, GL_STENCIL);
  log_error("glCopyPixels GL_STENCIL");
  GLubyte out[16];
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  for (int row = 0; row < 3; ++row) {
    glReadPixels(0, row, 10, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, out);
    log_bytes("stencil row", 10, out);
  }
  return case_finish();
}
