/* gluSphere in the four draw styles GLU_FILL, GLU_LINE, GLU_POINT and GLU_SILHOUETTE. */
#include <GL/glu.h>
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_unit_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  GLUquadric* q = gluNewQuadric();
  static const GLenum styles[4] = {GLU_FILL, GLU_LINE, GLU_POINT, GLU_SILHOUETTE};
  for (int i = 0; i < 4; ++i) {
    glLoadIdentity();
    glTranslatef((i & 1) ? 0.6f : -0.6f, (i & 2) ? -0.6f : 0.6f, 0);
    glRotatef(60, 1, 0, 0);
    glColor3f(1, 0.5f + 0.15f * (float)i, 1 - 0.25f * (float)i);
    gluQuadricDrawStyle(q, styles[i]);
    gluSphere(q, 0.5, 12, 8);
  }
  gluDeleteQuadric(q);
  return case_finish();
}
