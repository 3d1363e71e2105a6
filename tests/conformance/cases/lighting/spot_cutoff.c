/* A spot light with a 25 degree cutoff and exponent 0: a hard-edged disc on a plane. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_lighting_stage();

  GLfloat pos[4] = {0, 0, 1.5f, 1}, dir[3] = {0, 0, -1}, c[4] = {1, 1, 1, 1};
  glLightfv(GL_LIGHT0, GL_POSITION, pos);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, c);
  glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, dir);
  glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 25);
  case_grid(48);
  glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 95);
  log_error("GL_SPOT_CUTOFF 95");
  GLfloat got;
  glGetLightfv(GL_LIGHT0, GL_SPOT_CUTOFF, &got);
  log_float("GL_SPOT_CUTOFF", got);
  return case_finish();
}
