/* NaN and Inf vertices: triangles and lines using them are dropped, the valid ones still drawn. */
#include <math.h>
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_unit_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  const float nan = NAN, inf = INFINITY;
  glBegin(GL_TRIANGLES);
  glColor3f(0, 1, 0); /* valid */
  glVertex2f(-0.9f, -0.9f);
  glVertex2f(-0.1f, -0.9f);
  glVertex2f(-0.5f, -0.1f);
  glColor3f(1, 0, 0);
  glVertex2f(0.1f, -0.9f);
  glVertex2f(nan, -0.9f);
  glVertex2f(0.5f, -0.1f);
  glVertex2f(0.1f, 0.1f);
  glVertex2f(0.9f, 0.1f);
  glVertex2f(0.5f, inf);
  glVertex3f(-0.9f, 0.1f, 0);
  glVertex3f(-0.1f, 0.1f, -inf);
  glVertex3f(-0.5f, 0.9f, 0);
  glVertex4f(0.1f, 0.5f, 0, 1);
  glVertex4f(0.9f, 0.5f, 0, nan);
  glVertex4f(0.5f, 0.9f, 0, 1);
  glColor3f(0, 0, 1); /* valid again */
  glVertex2f(0.6f, -0.9f);
  glVertex2f(0.95f, -0.9f);
  glVertex2f(0.8f, -0.5f);
  glEnd();
  glColor3f(1, 1, 0);
  glBegin(GL_LINES);
  glVertex2f(-1, 0);
  glVertex2f(inf, 0);
  glEnd();
  return case_finish();
}
