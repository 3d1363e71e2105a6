/* Evaluated values do not update the current values (GL 1.5 §5.1): after glEvalCoord1 with
 * colour, normal, texture and index maps enabled, the current values are those set before. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 8, 8);
  const GLfloat v[2][3] = {{0, 0, 0}, {1, 1, 0}};
  const GLfloat c[2][4] = {{1, 0, 0, 1}, {0, 0, 1, 0}};
  const GLfloat n[2][3] = {{1, 0, 0}, {0, 1, 0}};
  const GLfloat t[2][4] = {{1, 2, 3, 4}, {2, 4, 6, 8}};
  const GLfloat idx[2] = {3, 5};
  glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 2, &v[0][0]);
  glMap1f(GL_MAP1_COLOR_4, 0, 1, 4, 2, &c[0][0]);
  glMap1f(GL_MAP1_NORMAL, 0, 1, 3, 2, &n[0][0]);
  glMap1f(GL_MAP1_TEXTURE_COORD_4, 0, 1, 4, 2, &t[0][0]);
  glMap1f(GL_MAP1_INDEX, 0, 1, 1, 2, idx);
  glEnable(GL_MAP1_VERTEX_3);
  glEnable(GL_MAP1_COLOR_4);
  glEnable(GL_MAP1_NORMAL);
  glEnable(GL_MAP1_TEXTURE_COORD_4);
  glEnable(GL_MAP1_INDEX);
  glColor4f(0.5f, 0.5f, 0.5f, 0.5f);
  glTexCoord4f(9, 9, 9, 9);
  glNormal3f(0, 0, -1);
  glIndexf(7);
  glBegin(GL_POINTS);
  glEvalCoord1f(0.5f);
  glEnd();
  GLfloat f[4];
  glGetFloatv(GL_CURRENT_COLOR, f);
  log_floats("GL_CURRENT_COLOR", 4, f);
  glGetFloatv(GL_CURRENT_TEXTURE_COORDS, f);
  log_floats("GL_CURRENT_TEXTURE_COORDS", 4, f);
  glGetFloatv(GL_CURRENT_NORMAL, f);
  log_floats("GL_CURRENT_NORMAL", 3, f);
  glGetFloatv(GL_CURRENT_INDEX, f);
  log_floats("GL_CURRENT_INDEX", 1, f);
  log_error("after evaluation");
  return case_finish();
}
