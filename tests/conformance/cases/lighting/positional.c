/* A positional light (w = 1) close to the sphere: the direction varies per vertex. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_lighting_stage();

  GLfloat pos[4] = {0.2f, 0.3f, 1.4f, 1}, c[4] = {1, 0.9f, 0.7f, 1};
  glLightfv(GL_LIGHT0, GL_POSITION, pos);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, c);
  case_sphere(32, 16);
  return case_finish();
}
