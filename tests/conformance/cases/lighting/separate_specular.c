/* GL_SEPARATE_SPECULAR_COLOR: without texturing the secondary colour is added back. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_lighting_stage();

  GLfloat pos[4] = {0.5f, 1, 1, 0}, white[4] = {1, 1, 1, 1}, c[4] = {0.2f, 0.3f, 0.8f, 1};
  glLightfv(GL_LIGHT0, GL_POSITION, pos);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, c);
  glLightfv(GL_LIGHT0, GL_SPECULAR, white);
  glMaterialfv(GL_FRONT, GL_SPECULAR, white);
  glMaterialf(GL_FRONT, GL_SHININESS, 16);
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
  case_sphere(32, 16);
  GLint v;
  glGetIntegerv(GL_LIGHT_MODEL_COLOR_CONTROL, &v);
  log_int("GL_LIGHT_MODEL_COLOR_CONTROL", v);
  return case_finish();
}
