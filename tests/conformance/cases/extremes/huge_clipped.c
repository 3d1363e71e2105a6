/* Vertices at +-1e30 and 1e38 (unscaled) are clipped, not overflowed: half-planes and wedges. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_unit_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  glBegin(GL_TRIANGLES);
  glColor3f(1, 0, 0);
  glVertex2f(-0.9f, -0.9f);
  glVertex2f(1e30f, -0.9f);
  glVertex2f(-0.9f, -0.5f);
  glColor3f(0, 1, 0);
  glVertex2f(0, 0);
  glVertex2f(1e38f, 1e38f);
  glVertex2f(-1e38f, 1e38f);
  glEnd();
  glColor3f(1, 1, 0);
  glBegin(GL_LINES);
  glVertex2f(-1e30f, 0.2f);
  glVertex2f(1e30f, -0.2f);
  glEnd();
  return case_finish();
}
