/* Fragments killed by the alpha test write no depth: a cut-out quad in front, then a quad
 * behind it with GL_LESS shows through the killed part only. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_ALPHA_TEST);
  glAlphaFunc(GL_GEQUAL, 0.5f);
  glBegin(GL_QUADS); /* alpha ramp left (0) to right (1), near */
  glColor4f(1, 0.2f, 0.2f, 0);
  glVertex3f(0, 0, 0.5f);
  glColor4f(1, 0.2f, 0.2f, 1);
  glVertex3f(64, 0, 0.5f);
  glVertex3f(64, 64, 0.5f);
  glColor4f(1, 0.2f, 0.2f, 0);
  glVertex3f(0, 64, 0.5f);
  glEnd();
  glDisable(GL_ALPHA_TEST);
  glColor3f(0.2f, 0.4f, 1);
  glBegin(GL_QUADS); /* far */
  glVertex3f(8, 8, -0.5f);
  glVertex3f(56, 8, -0.5f);
  glVertex3f(56, 56, -0.5f);
  glVertex3f(8, 56, -0.5f);
  glEnd();
  GLfloat d[2];
  glReadPixels(10, 32, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &d[0]);
  glReadPixels(50, 32, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &d[1]);
  log_floats("depth at x 10, 50", 2, d);
  return case_finish();
}
