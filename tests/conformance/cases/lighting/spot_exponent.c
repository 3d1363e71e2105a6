/* A spot light with exponent 30 inside a 60 degree cone: a soft falloff. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_lighting_stage();

  GLfloat pos[4] = {0, 0, 1.2f, 1}, dir[3] = {0, 0, -1}, c[4] = {1, 1, 1, 1};
  glLightfv(GL_LIGHT0, GL_POSITION, pos);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, c);
  glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, dir);
  glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 60);
  glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 30);
  case_grid(32);
  glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 200);
  log_error("GL_SPOT_EXPONENT 200");
  return case_finish();
}
