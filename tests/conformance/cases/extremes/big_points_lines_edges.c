/* Size-20 points and width-9 lines crossing the window edges are cut, not wrapped or dropped. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  glPointSize(20);
  glBegin(GL_POINTS);
  glColor3f(1, 0, 0);
  glVertex2f(0, 0);
  glColor3f(0, 1, 0);
  glVertex2f(64, 32);
  glColor3f(0, 0, 1);
  glVertex2f(32, 66);
  glEnd();
  glLineWidth(9);
  glColor3f(1, 1, 0);
  glBegin(GL_LINES);
  glVertex2f(-10, 50);
  glVertex2f(30, 40);
  glVertex2f(40, -5);
  glVertex2f(70, 20);
  glEnd();
  return case_finish();
}
