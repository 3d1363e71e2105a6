/* GLU_INSIDE orientation and GLU_FLAT normals: the inside of a sphere (left) and a faceted one
 * (right). */
#include <GL/glu.h>
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_unit_projection();
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_CULL_FACE);
  GLUquadric* q = gluNewQuadric();
  glTranslatef(-0.6f, 0, 0);
  gluQuadricOrientation(q, GLU_INSIDE);
  gluSphere(q, 0.55, 16, 12); /* the far half faces the viewer: its inside is lit */
  gluQuadricOrientation(q, GLU_OUTSIDE);
  gluQuadricNormals(q, GLU_FLAT);
  glTranslatef(1.2f, 0, 0);
  gluSphere(q, 0.55, 10, 6);
  gluDeleteQuadric(q);
  return case_finish();
}
