/* The bitmap colour is the raster colour latched at glRasterPos (the current colour then), with
 * texcoords and depth of the raster position: bitmaps behind a quad fail the depth test. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 32, 32);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  static GLubyte ones[8 * 8 / 8];
  for (int i = 0; i < (int)sizeof ones; ++i) ones[i] = 0xFF;
  glEnable(GL_DEPTH_TEST);
  glColor3f(0.5f, 0.5f, 0.5f);
  glRecti(16, 0, 32, 32); /* depth 0.5 */
  for (int i = 0; i < 4; ++i) {
    glColor3f(i & 1 ? 1.0f : 0.0f, i & 2 ? 1.0f : 0.0f, 1.0f);
    glRasterPos3f(2.0f + 7 * i, 4.0f, i % 2 ? 0.5f : -0.5f); /* depths 0.75 and 0.25 */
    glColor3f(1, 0, 0);                                      /* after glRasterPos: not used */
    glBitmap(6, 6, 0, 0, 0, 8, ones);
    glBitmap(6, 6, 0, 0, 0, 8, ones);
  }
  log_error("glBitmap");
  return case_finish();
}
