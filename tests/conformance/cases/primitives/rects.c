/* glRect in its four types and with reversed corners (a clockwise, still filled rectangle). */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  glColor3f(1, 0, 0);
  glRectf(2.5f, 2.5f, 30.5f, 30.5f);
  glColor3f(0, 1, 0);
  glRecti(34, 2, 62, 30);
  glColor3f(0, 0, 1);
  GLdouble a[2] = {2, 34}, b[2] = {30, 62};
  glRectdv(a, b);
  glColor3f(1, 1, 0);
  glRects(62, 62, 34, 34);
  log_error("after glRect*");
  return case_finish();
}
