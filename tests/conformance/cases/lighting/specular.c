/* Specular term only, viewer at infinity: the highlight halfway between light and +z. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_lighting_stage();

  GLfloat pos[4] = {-1, 1, 1, 0}, white[4] = {1, 1, 1, 1};
  glLightfv(GL_LIGHT0, GL_POSITION, pos);
  glLightfv(GL_LIGHT0, GL_SPECULAR, white);
  glMaterialfv(GL_FRONT, GL_SPECULAR, white);
  glMaterialf(GL_FRONT, GL_SHININESS, 20);
  case_sphere(32, 16);
  GLfloat s;
  glGetMaterialfv(GL_FRONT, GL_SHININESS, &s);
  log_float("GL_SHININESS", s);
  return case_finish();
}
