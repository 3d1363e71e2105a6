/* glPolygonMode(GL_FRONT_AND_BACK, GL_LINE): outlines follow the vertex colours, smooth. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_unit_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  glBegin(GL_TRIANGLES);
  glColor3f(1, 0, 0);
  glVertex2f(-1, -1);
  glColor3f(0, 1, 0);
  glVertex2f(1, -1);
  glColor3f(0, 0, 1);
  glVertex2f(0, 1);
  glEnd();
  GLint m[2];
  glGetIntegerv(GL_POLYGON_MODE, m);
  log_ints("GL_POLYGON_MODE", 2, m);
  return case_finish();
}
