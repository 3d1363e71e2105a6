/* glDrawPixels GL_STENCIL_INDEX under the stencil write mask (GL 1.5 4.2.2: the mask controls
 * every write of the stencil planes); read back as stencil indices. */
#include "case.h"

int main(int argc, char** argv) {
  case_init_ext(argc, argv, 16, 8, OSMESA_RGBA, GL_UNSIGNED_BYTE, 24, 8, 0);
  case_pixel_projection();
  glClearStencil(0x80);
  glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  GLubyte ub[8] = {0, 1, 2, 3, 250, 251, 252, 253};
  glStencilMask(0x3F);
  glRasterPos2i(0, 0);
  glDrawPixels(8, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, ub);
  glStencilMask(0xF0);
  glRasterPos2i(0, 1);
  glDrawPixels(8, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, ub);
  log_error("glDrawPixels GL_STENCIL_INDEX");
  GLubyte out[8];
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  for (int row = 0; row < 2; ++row) {
    glReadPixels(0, row, 8, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, out);
    log_bytes("stencil row", 8, out);
  }
  return case_finish();
}
