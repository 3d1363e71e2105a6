/* The scissor box clips wide lines and large points pixel by pixel; the box may leave the window.
 */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_SCISSOR_TEST);
  glScissor(10, 10, 44, 44);
  glLineWidth(3);
  glPointSize(7);
  glColor3f(1, 1, 1);
  glBegin(GL_LINES);
  glVertex2f(0, 32);
  glVertex2f(64, 40);
  glEnd();
  glBegin(GL_POINTS);
  glVertex2f(11, 11);
  glVertex2f(53, 53);
  glEnd();
  glScissor(-10, 50, 30, 100);
  glColor3f(1, 0, 0);
  glRectf(0, 0, 64, 64);
  log_int("glIsEnabled(GL_SCISSOR_TEST)", glIsEnabled(GL_SCISSOR_TEST));
  return case_finish();
}
