/* glEdgeFlagPointer with GL_LINE polygon mode: a triangle fan drawn without its inner edges. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  static const GLfloat v[6][2] = {{32, 32}, {60, 32}, {46, 58}, {18, 58}, {4, 32}, {32, 4}};
  static const GLboolean e[6] = {GL_FALSE, GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE};
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_EDGE_FLAG_ARRAY);
  glVertexPointer(2, GL_FLOAT, 0, v);
  glEdgeFlagPointer(0, e);
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  glColor3f(1, 1, 1);
  glDrawArrays(GL_POLYGON, 0, 6);
  static const GLubyte tri[6] = {0, 1, 2, 0, 3, 4};
  glColor3f(1, 0.4f, 0);
  glTranslatef(0.5f, 0.5f, 0);
  glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_BYTE, tri);
  return case_finish();
}
