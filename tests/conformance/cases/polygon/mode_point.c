/* glPolygonMode GL_POINT with point size 4: only the vertices of each polygon are drawn. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_unit_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
  glPointSize(4);
  glBegin(GL_QUADS);
  glColor3f(1, 0, 0);
  glVertex2f(-0.8f, -0.8f);
  glColor3f(0, 1, 0);
  glVertex2f(0.8f, -0.8f);
  glColor3f(0, 0, 1);
  glVertex2f(0.8f, 0.8f);
  glColor3f(1, 1, 1);
  glVertex2f(-0.8f, 0.8f);
  glEnd();
  return case_finish();
}
