/* Quadratic attenuation, 1 / (1 + 4 d^2), of a positional light over a plane. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_lighting_stage();

  GLfloat pos[4] = {0.3f, -0.2f, 0.3f, 1}, c[4] = {1, 1, 1, 1};
  glLightfv(GL_LIGHT0, GL_POSITION, pos);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, c);
  glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 4);
  case_grid(24);
  return case_finish();
}
