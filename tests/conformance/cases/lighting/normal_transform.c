/* Normals transform by the inverse transpose: a sphere squashed by glScale, GL_NORMALIZE on. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_lighting_stage();

  GLfloat pos[4] = {1, 1, 1, 0}, c[4] = {1, 1, 1, 1};
  glLightfv(GL_LIGHT0, GL_POSITION, pos);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, c);
  glEnable(GL_NORMALIZE);
  glScalef(1, 0.4f, 1);
  glRotatef(30, 0, 0, 1);
  case_sphere(32, 16);
  return case_finish();
}
