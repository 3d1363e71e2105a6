/* Coordinates up to 1e30 scaled down by glScale(1e-30) draw the same as ordinary ones. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_unit_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  glPushMatrix();
  glScalef(1e-30f, 1e-30f, 1);
  glBegin(GL_TRIANGLES);
  glColor3f(1, 0, 0);
  glVertex2f(-1e30f, -1e30f);
  glColor3f(0, 1, 0);
  glVertex2f(1e30f, -0.5e30f);
  glColor3f(0, 0, 1);
  glVertex2f(0, 1e30f);
  glEnd();
  glPopMatrix();
  glScalef(1e20f, 1e20f, 1);
  glColor3f(1, 1, 1);
  glBegin(GL_LINES);
  glVertex2f(-1e-20f, 0.5e-20f);
  glVertex2f(1e-20f, 0.9e-20f);
  glEnd();
  return case_finish();
}
