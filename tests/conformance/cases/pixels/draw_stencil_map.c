/* glDrawPixels GL_STENCIL_INDEX through GL_PIXEL_MAP_S_TO_S (GL_MAP_STENCIL, index masked by the
 * map size) after other stencil draws; stencil read back. */
#include "case.h"

int main(int argc, char** argv) {
  case_init_ext(argc, argv, 16, 8, OSMESA_RGBA, GL_UNSIGNED_BYTE, 24, 8, 0);
  case_pixel_projection();
  glClearStencil(0x80);
  glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  GLubyte ub[8] = {0, 1, 2, 3, 250, 251, 252, 253};
  GLubyte ub2[8] = {0, 1, 2, 3, 250, 251, 252, 253}; /* Mesa caches glDrawPixels by pointer */
  glRasterPos2i(0, 0);
  glDrawPixels(8, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, ub);
  GLshort sh[8] = {-1, -2, 300, 255, 256, 7, 8, 9};
  glRasterPos2i(0, 1);
  glDrawPixels(8, 1, GL_STENCIL_INDEX, GL_SHORT, sh);
  const GLuint map[4] = {40, 41, 42, 43};
  glPixelMapuiv(GL_PIXEL_MAP_S_TO_S, 4, map);
  glPixelTransferi(GL_MAP_STENCIL, GL_TRUE);
  glRasterPos2i(0, 3);
  glDrawPixels(8, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, ub2);
  glPixelTransferi(GL_MAP_STENCIL, GL_FALSE);
  log_error("glDrawPixels GL_STENCIL_INDEX");
  GLubyte out[8];
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  for (int row = 0; row < 4; ++row) {
    glReadPixels(0, row, 8, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, out);
    log_bytes("stencil row", 8, out);
  }
  glPixelTransferi(GL_INDEX_SHIFT, -1);
  glReadPixels(0, 0, 8, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, out);
  log_bytes("row 0 read with shift -1", 8, out);
  return case_finish();
}
