/* glLightf, glLightModelf and glMaterialf take only single-valued parameters: a vector one is
 * GL_INVALID_ENUM (GL 1.5 section 2.14.2) and changes nothing. (Mesa 22 accepts them and,
 * for glMaterialf, reads past the scalar, so the material is not logged.) */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 8, 8);
  glLightf(GL_LIGHT0, GL_AMBIENT, 1);
  log_error("glLightf(GL_AMBIENT)");
  glLightModelf(GL_LIGHT_MODEL_AMBIENT, 1);
  log_error("glLightModelf(GL_LIGHT_MODEL_AMBIENT)");
  glMaterialf(GL_FRONT, GL_DIFFUSE, 1);
  log_error("glMaterialf(GL_DIFFUSE)");
  GLfloat v[4];
  glGetLightfv(GL_LIGHT0, GL_AMBIENT, v);
  log_floats("GL_LIGHT0 GL_AMBIENT", 4, v);
  glGetFloatv(GL_LIGHT_MODEL_AMBIENT, v);
  log_floats("GL_LIGHT_MODEL_AMBIENT", 4, v);
  return case_finish();
}
