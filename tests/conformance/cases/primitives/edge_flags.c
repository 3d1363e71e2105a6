/* Edge flags: in GL_LINE polygon mode only edges that start at a flagged vertex are drawn. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  glColor3f(1, 1, 1);
  glBegin(GL_TRIANGLES); /* a quad as two triangles, the shared diagonal hidden */
  glEdgeFlag(GL_TRUE);
  glVertex2f(8, 8);
  glVertex2f(56, 8);
  glEdgeFlag(GL_FALSE);
  glVertex2f(56, 56);
  glEdgeFlag(GL_TRUE);
  glVertex2f(56, 56);
  glVertex2f(8, 56);
  glEdgeFlag(GL_FALSE);
  glVertex2f(8, 8);
  glEnd();
  GLboolean flag;
  glGetBooleanv(GL_EDGE_FLAG, &flag);
  log_int("GL_EDGE_FLAG", flag);
  return case_finish();
}
