/* gluCylinder (a cone), gluDisk with a hole and gluPartialDisk, lit with smooth normals. */
#include <GL/glu.h>
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_unit_projection();
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_DEPTH_TEST);
  GLUquadric* q = gluNewQuadric();
  glPushMatrix();
  glTranslatef(-0.6f, 0.3f, 0);
  glRotatef(-70, 1, 0, 0);
  gluCylinder(q, 0.4, 0.1, 0.8, 16, 4);
  glPopMatrix();
  glPushMatrix();
  glTranslatef(0.6f, 0.5f, 0);
  gluDisk(q, 0.2, 0.5, 20, 3);
  glPopMatrix();
  glTranslatef(0, -0.6f, 0);
  gluPartialDisk(q, 0.1, 0.5, 16, 2, 30, 240);
  gluDeleteQuadric(q);
  return case_finish();
}
