/* glDepthMask(GL_FALSE): the first quad is drawn but leaves no depth, so the later far quad covers
 * it. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthMask(GL_FALSE);
  glColor3f(1, 0, 0);
  glBegin(GL_QUADS);
  glVertex3f(8, 8, -0.5f);
  glVertex3f(40, 8, -0.5f);
  glVertex3f(40, 40, -0.5f);
  glVertex3f(8, 40, -0.5f);
  glEnd();
  GLboolean m;
  glGetBooleanv(GL_DEPTH_WRITEMASK, &m);
  log_int("GL_DEPTH_WRITEMASK", m);
  glDepthMask(GL_TRUE);
  glColor3f(0, 0, 1);
  glBegin(GL_QUADS);
  glVertex3f(24, 24, 0.5f);
  glVertex3f(56, 24, 0.5f);
  glVertex3f(56, 56, 0.5f);
  glVertex3f(24, 56, 0.5f);
  glEnd();
  glDepthMask(GL_FALSE);
  glClear(GL_DEPTH_BUFFER_BIT); /* the mask also applies to glClear */
  glDepthMask(GL_TRUE);
  glColor3f(0, 1, 0);
  glRectf(30, 2, 62, 34); /* z = 0: hidden where the blue quad wrote depth */
  return case_finish();
}
