/* glCullFace(GL_FRONT) removes front (counter-clockwise) faces. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_FRONT);
  glBegin(GL_TRIANGLES);
  glColor3f(0, 1, 0); /* counter-clockwise */
  glVertex2f(4, 4);
  glVertex2f(28, 4);
  glVertex2f(16, 28);
  glColor3f(1, 0, 0); /* clockwise */
  glVertex2f(36, 4);
  glVertex2f(48, 28);
  glVertex2f(60, 4);
  glEnd();
  glColor3f(1, 1, 0);
  glBegin(GL_LINES);
  glVertex2f(4, 40);
  glVertex2f(60, 56);
  glEnd();
  glBegin(GL_POINTS);
  glVertex2f(32.5f, 36.5f);
  glEnd();
  return case_finish();
}
