/* One directional light, diffuse term only: n.L shading of a sphere. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_lighting_stage();
  GLfloat pos[4] = {1, 1, 1, 0}, diffuse[4] = {0.9f, 0.6f, 0.3f, 1};
  glLightfv(GL_LIGHT0, GL_POSITION, pos);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
  case_sphere(32, 16);
  GLfloat got[4];
  glGetLightfv(GL_LIGHT0, GL_POSITION, got);
  log_floats("GL_POSITION", 4, got);
  glGetMaterialfv(GL_FRONT, GL_DIFFUSE, got);
  log_floats("GL_DIFFUSE (material default)", 4, got);
  return case_finish();
}
