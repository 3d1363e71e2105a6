/* Classic transparency: a lit sphere, then translucent quads blended over it with
 * depth testing on and depth writes off. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 96, 96);
  case_lighting_stage();
  static const GLfloat white[4] = {1, 1, 1, 1};
  glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
  case_sphere(24, 16);
  glDisable(GL_LIGHTING);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glDepthMask(GL_FALSE);
  glColor4f(1, 0.2f, 0.1f, 0.4f);
  glRectf(-1.1f, -0.3f, 1.1f, 0.3f);
  glColor4f(0.1f, 0.3f, 1, 0.6f);
  glBegin(GL_TRIANGLES);
  glVertex3f(-0.9f, -0.9f, 1.5f);
  glVertex3f(0.9f, -0.9f, 1.5f);
  glColor4f(0.1f, 1, 0.3f, 0.1f);
  glVertex3f(0, 0.9f, -1.5f);
  glEnd();
  GLboolean b;
  glGetBooleanv(GL_BLEND, &b);
  log_int("GL_BLEND", b);
  return case_finish();
}
