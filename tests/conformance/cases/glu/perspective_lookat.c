/* gluPerspective and gluLookAt framing a lit GLU sphere; both matrices are logged. */
#include <GL/glu.h>
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 96, 64);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  gluPerspective(40, 1.5, 1, 20);
  GLfloat m[16];
  glGetFloatv(GL_PROJECTION_MATRIX, m);
  log_floats("GL_PROJECTION_MATRIX", 16, m);
  glMatrixMode(GL_MODELVIEW);
  gluLookAt(3, 2, 4, 0, 0, 0, 0, 1, 0);
  glGetFloatv(GL_MODELVIEW_MATRIX, m);
  log_floats("GL_MODELVIEW_MATRIX", 16, m);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  GLUquadric* q = gluNewQuadric();
  gluSphere(q, 1, 24, 16);
  glTranslatef(1.5f, 0, 0);
  gluSphere(q, 0.4, 12, 8);
  gluDeleteQuadric(q);
  return case_finish();
}
