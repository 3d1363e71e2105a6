/* gluOrtho2D, and gluPickMatrix zooming the projection onto a 16 x 16 pixel region. */
#include <GL/glu.h>
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  gluOrtho2D(0, 64, 0, 64);
  GLfloat m[16];
  glGetFloatv(GL_PROJECTION_MATRIX, m);
  log_floats("gluOrtho2D matrix", 16, m);
  glLoadIdentity();
  GLint vp[4] = {0, 0, 64, 64};
  gluPickMatrix(20, 20, 16, 16, vp);
  gluOrtho2D(0, 64, 0, 64);
  glGetFloatv(GL_PROJECTION_MATRIX, m);
  log_floats("gluPickMatrix * gluOrtho2D", 16, m);
  glMatrixMode(GL_MODELVIEW);
  glBegin(GL_TRIANGLES);
  glColor3f(1, 0, 0);
  glVertex2f(12, 12);
  glColor3f(0, 1, 0);
  glVertex2f(28, 14);
  glColor3f(0, 0, 1);
  glVertex2f(18, 28);
  glEnd();
  return case_finish();
}
