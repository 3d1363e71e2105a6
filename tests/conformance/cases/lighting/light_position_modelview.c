/* GL_POSITION is transformed by the modelview current when it is set, not when drawing. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_lighting_stage();

  GLfloat pos[4] = {0, 0, 1, 0}, c[4] = {0.4f, 1, 0.6f, 1};
  glLightfv(GL_LIGHT0, GL_DIFFUSE, c);
  glPushMatrix();
  glRotatef(-60, 0, 1, 0); /* the light comes from the left */
  glLightfv(GL_LIGHT0, GL_POSITION, pos);
  glPopMatrix();
  case_sphere(32, 16);
  GLfloat got[4];
  glGetLightfv(GL_LIGHT0, GL_POSITION, got);
  log_floats("GL_POSITION (eye coordinates)", 4, got);
  return case_finish();
}
