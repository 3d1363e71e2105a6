/* A light's ambient term only, against a material ambient colour. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_lighting_stage();

  GLfloat amb[4] = {0.8f, 0.6f, 0.4f, 1}, mat[4] = {0.5f, 0.9f, 1, 1};
  glLightfv(GL_LIGHT0, GL_AMBIENT, amb);
  glMaterialfv(GL_FRONT, GL_AMBIENT, mat);
  case_sphere(24, 12);
  GLfloat got[4];
  glGetLightfv(GL_LIGHT0, GL_AMBIENT, got);
  log_floats("GL_LIGHT0 GL_AMBIENT", 4, got);
  glGetMaterialfv(GL_FRONT, GL_AMBIENT, got);
  log_floats("GL_FRONT GL_AMBIENT", 4, got);
  return case_finish();
}
