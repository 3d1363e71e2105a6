/* A spot direction set under a rotated modelview is transformed by its upper 3x3. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_lighting_stage();

  GLfloat pos[4] = {0, 0, 1, 1}, dir[3] = {0, 0, -1}, c[4] = {1, 0.8f, 0.4f, 1};
  glLightfv(GL_LIGHT0, GL_DIFFUSE, c);
  glLightfv(GL_LIGHT0, GL_POSITION, pos);
  glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 30);
  glPushMatrix();
  glRotatef(25, 1, 1, 0);
  glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, dir);
  glPopMatrix();
  case_grid(48);
  GLfloat got[3];
  glGetLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, got);
  log_floats("GL_SPOT_DIRECTION (eye coordinates)", 3, got);
  return case_finish();
}
