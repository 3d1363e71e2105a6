/* A zero scale under lighting: glScalef(0, 0, 0) draws nothing, glScalef(1, 1, 0) a flat disc; no
 * crash. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_lighting_stage();
  GLfloat pos[4] = {0, 0, 1, 0}, c[4] = {0.5f, 1, 0.5f, 1};
  glLightfv(GL_LIGHT0, GL_POSITION, pos);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, c);
  glEnable(GL_NORMALIZE);
  glPushMatrix();
  glScalef(0, 0, 0);
  case_sphere(16, 8);
  glPopMatrix();
  glTranslatef(0.5f, 0, 0);
  glScalef(0.5f, 0.5f, 0);
  case_sphere(16, 8);
  log_error("after drawing with singular matrices");
  return case_finish();
}
