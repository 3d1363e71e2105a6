/* glCopyPixels GL_COLOR: a drawn pattern copied elsewhere, unzoomed, zoomed (2, 0.6, -1), and with
 * scale/bias applied on the copy. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  glShadeModel(GL_SMOOTH);
  glBegin(GL_QUADS);
  glColor3f(1, 0, 0);
  glVertex2i(0, 0);
  glColor3f(0, 1, 0);
  glVertex2i(16, 0);
  glColor3f(0, 0, 1);
  glVertex2i(16, 16);
  glColor3f(1, 1, 1);
  glVertex2i(0, 16);
  glEnd();
  glRasterPos2i(20, 0);
  glCopyPixels(0, 0, 16, 16, GL_COLOR);
  glPixelZoom(2, 2);
  glRasterPos2i(0, 20);
  glCopyPixels(0, 0, 16, 16, GL_COLOR);
  glPixelZoom(0.6f, 0.6f);
  glRasterPos2i(40, 0);
  glCopyPixels(0, 0, 16, 16, GL_COLOR);
  glPixelZoom(-1, 1);
  glRasterPos2i(63, 20);
  glCopyPixels(0, 0, 16, 16, GL_COLOR);
  glPixelZoom(1, 1);
  glPixelTransferf(GL_RED_SCALE, 0.5f);
  glPixelTransferf(GL_BLUE_BIAS, 0.5f);
  glRasterPos2i(40, 44);
  glCopyPixels(0, 0, 16, 16, GL_COLOR);
  log_error("glCopyPixels");
  return case_finish();
}
