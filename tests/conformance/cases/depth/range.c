/* glDepthRange(0.25, 0.75) and reversed (1, 0) change which of two crossing quads wins. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glMatrixMode(GL_PROJECTION);
  glOrtho(0, 64, 0, 64, -1, 1);
  for (int k = 0; k < 2; ++k) {
    if (k)
      glDepthRange(1, 0);
    else
      glDepthRange(0.25, 0.75);
    float y = k ? 34.0f : 2.0f;
    glBegin(GL_QUADS); /* z from -1 (left) to 1 (right) */
    glColor3f(1, 0.3f, 0);
    glVertex3f(2, y, 1);
    glVertex3f(62, y, -1);
    glVertex3f(62, y + 28, -1);
    glVertex3f(2, y + 28, 1);
    glColor3f(0, 0.6f, 1); /* z from 1 (left) to -1 (right) */
    glVertex3f(2, y + 4, -1);
    glVertex3f(62, y + 4, 1);
    glVertex3f(62, y + 24, 1);
    glVertex3f(2, y + 24, -1);
    glEnd();
  }
  GLfloat r[2];
  glGetFloatv(GL_DEPTH_RANGE, r);
  log_floats("GL_DEPTH_RANGE", 2, r);
  glDepthRange(-1, 2);
  glGetFloatv(GL_DEPTH_RANGE, r);
  log_floats("GL_DEPTH_RANGE after glDepthRange(-1, 2): clamped", 2, r);
  return case_finish();
}
