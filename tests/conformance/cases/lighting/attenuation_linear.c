/* Linear attenuation, 1 / (1 + 2 d), of a positional light over a plane. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_lighting_stage();

  GLfloat pos[4] = {-0.4f, 0.2f, 0.4f, 1}, c[4] = {1, 1, 1, 1};
  glLightfv(GL_LIGHT0, GL_POSITION, pos);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, c);
  glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 2);
  case_grid(24);
  return case_finish();
}
