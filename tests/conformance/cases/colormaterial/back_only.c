/* glColorMaterial(GL_BACK, ...) leaves the front material alone; disabling stops tracking. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_lighting_stage();
  GLfloat pos[4] = {0.6f, 0.8f, 1, 0}, amb[4] = {0.3f, 0.3f, 0.3f, 1},
          dif[4] = {0.7f, 0.7f, 0.7f, 1};
  GLfloat spec[4] = {0.8f, 0.8f, 0.8f, 1};
  glLightfv(GL_LIGHT0, GL_POSITION, pos);
  glLightfv(GL_LIGHT0, GL_AMBIENT, amb);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, dif);
  glLightfv(GL_LIGHT0, GL_SPECULAR, spec);
  glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
  glMaterialf(GL_FRONT, GL_SHININESS, 20);
  glColorMaterial(GL_BACK, GL_DIFFUSE);
  glEnable(GL_COLOR_MATERIAL);
  glColor3f(1, 0, 0);
  case_sphere(24, 12);
  GLfloat got[4];
  glGetMaterialfv(GL_FRONT, GL_DIFFUSE, got);
  log_floats("GL_FRONT GL_DIFFUSE", 4, got);
  glGetMaterialfv(GL_BACK, GL_DIFFUSE, got);
  log_floats("GL_BACK GL_DIFFUSE", 4, got);
  glDisable(GL_COLOR_MATERIAL);
  glColor3f(0, 1, 0);
  glGetMaterialfv(GL_BACK, GL_DIFFUSE, got);
  log_floats("GL_BACK GL_DIFFUSE after disabling", 4, got);
  glColorMaterial(GL_FRONT, GL_SHININESS);
  log_error("glColorMaterial(GL_SHININESS)");
  return case_finish();
}
