/* glMaterial on GL_FRONT, GL_BACK and GL_FRONT_AND_BACK, read back per face. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_lighting_stage();

  GLfloat a[4] = {0.9f, 0.1f, 0.1f, 1}, b[4] = {0.1f, 0.1f, 0.9f, 1}, got[4];
  GLfloat pos[4] = {0, 0, 1, 0}, white[4] = {1, 1, 1, 1};
  glLightfv(GL_LIGHT0, GL_POSITION, pos);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
  glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, a);
  glMaterialfv(GL_BACK, GL_DIFFUSE, b);
  case_sphere(24, 12);
  glGetMaterialfv(GL_FRONT, GL_DIFFUSE, got);
  log_floats("GL_FRONT GL_DIFFUSE", 4, got);
  glGetMaterialfv(GL_BACK, GL_DIFFUSE, got);
  log_floats("GL_BACK GL_DIFFUSE", 4, got);
  glGetMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, got);
  log_error("glGetMaterialfv(GL_FRONT_AND_BACK)");
  glMaterialfv(GL_FRONT, GL_POSITION, a);
  log_error("glMaterialfv(GL_POSITION)");
  return case_finish();
}
