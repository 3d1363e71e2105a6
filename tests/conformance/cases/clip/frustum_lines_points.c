/* View-volume clipping of lines and points: lines are cut at the edges, points outside vanish. */
#include <math.h>
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_unit_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  glBegin(GL_LINES);
  for (int i = 0; i < 12; ++i) {
    float a = (float)i * 0.5235988f;
    glColor3f(1, 1, 1);
    glVertex2f(0, 0);
    glColor3f((float)(i & 1), (float)((i >> 1) & 1), 1);
    glVertex2f(3 * cosf(a), 3 * sinf(a));
  }
  glEnd();
  glPointSize(3);
  glBegin(GL_POINTS);
  glColor3f(1, 1, 0);
  for (int i = -3; i <= 3; ++i) glVertex2f(0.4f * (float)i, 0.8f);
  glEnd();
  return case_finish();
}
