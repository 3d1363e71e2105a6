/* With every colour channel masked, a depth-only pass still lays down depth that hides later quads.
 */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  glBegin(GL_TRIANGLES);
  glVertex3f(4, 4, 0.8f);
  glVertex3f(60, 4, 0.8f);
  glVertex3f(32, 60, 0.8f);
  glEnd();
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glColor3f(0, 1, 0);
  glRectf(0, 0, 64, 64); /* z = 0: fails where the invisible triangle is */
  return case_finish();
}
