/* GL_LIGHT_MODEL_LOCAL_VIEWER: the view vector points to the eye per vertex, so the highlight
 * moves onto the plane (left: infinite viewer, uniform; right: local viewer). */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_lighting_stage();

  GLfloat pos[4] = {0, 0.5f, 1, 0}, white[4] = {1, 1, 1, 1};
  glLightfv(GL_LIGHT0, GL_POSITION, pos);
  glLightfv(GL_LIGHT0, GL_SPECULAR, white);
  glMaterialfv(GL_FRONT, GL_SPECULAR, white);
  glMaterialf(GL_FRONT, GL_SHININESS, 40);
  glTranslatef(0, 0, -1.5f); /* in front of the eye at the origin */
  glScalef(0.5f, 1, 1);
  glTranslatef(-1.05f, 0, 0);
  case_grid(32);
  glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
  glTranslatef(2.1f, 0, 0);
  case_grid(32);
  GLint v;
  glGetIntegerv(GL_LIGHT_MODEL_LOCAL_VIEWER, &v);
  log_int("GL_LIGHT_MODEL_LOCAL_VIEWER", v);
  return case_finish();
}
