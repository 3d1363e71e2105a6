/* GL_QUADS, a square and a non-planar-looking trapezoid; flat takes the fourth vertex (left).
 * Smooth quads show how the quad is split (softpipe and llvmpipe split differently). */
#include "case.h"

static void draw(void) {
  glBegin(GL_QUADS);
  glColor3f(1, 0, 0);
  glVertex2f(4, 4);
  glColor3f(0, 1, 0);
  glVertex2f(28, 4);
  glColor3f(0, 0, 1);
  glVertex2f(28, 28);
  glColor3f(1, 1, 0);
  glVertex2f(4, 28);

  glColor3f(0, 1, 1);
  glVertex2f(34, 34);
  glColor3f(1, 0, 1);
  glVertex2f(62, 38);
  glColor3f(1, 1, 1);
  glVertex2f(56, 60);
  glColor3f(0.2f, 0.2f, 0.2f);
  glVertex2f(38, 54);
  glEnd();
}

int main(int argc, char** argv) {
  case_init(argc, argv, 128, 64);
  case_flat_and_smooth(draw);
  return case_finish();
}
