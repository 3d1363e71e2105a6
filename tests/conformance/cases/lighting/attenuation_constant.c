/* Constant attenuation 2.5 of a positional light over a tessellated plane. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_lighting_stage();

  GLfloat pos[4] = {0, 0, 0.5f, 1}, c[4] = {1, 1, 1, 1};
  glLightfv(GL_LIGHT0, GL_POSITION, pos);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, c);
  glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 2.5f);
  case_grid(24);
  GLfloat k;
  glGetLightfv(GL_LIGHT0, GL_CONSTANT_ATTENUATION, &k);
  log_float("GL_CONSTANT_ATTENUATION", k);
  glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, -1);
  log_error("negative GL_CONSTANT_ATTENUATION");
  return case_finish();
}
