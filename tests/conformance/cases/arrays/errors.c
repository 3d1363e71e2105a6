/* Vertex array errors: bad sizes, types, strides, counts and modes leave the state unchanged. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 16, 16);
  static GLfloat v[8];
  glVertexPointer(1, GL_FLOAT, 0, v);
  log_error("glVertexPointer(size 1)");
  glVertexPointer(2, GL_UNSIGNED_BYTE, 0, v);
  log_error("glVertexPointer(GL_UNSIGNED_BYTE)");
  glColorPointer(3, GL_FLOAT, -4, v);
  log_error("glColorPointer(stride -4)");
  glNormalPointer(GL_UNSIGNED_INT, 0, v);
  log_error("glNormalPointer(GL_UNSIGNED_INT)");
  glDrawArrays(GL_TRIANGLES, 0, -1);
  log_error("glDrawArrays(count -1)");
  glDrawArrays(0x1234, 0, 3); /* not GL_POLYGON + 1: that is GL_LINES_ADJACENCY in GL 3.2 */
  log_error("glDrawArrays(bad mode)");
  glEnableClientState(GL_LIGHTING);
  log_error("glEnableClientState(GL_LIGHTING)");
  glInterleavedArrays(GL_RGBA, 0, v);
  log_error("glInterleavedArrays(GL_RGBA)");
  GLint size;
  glGetIntegerv(GL_VERTEX_ARRAY_SIZE, &size);
  log_int("GL_VERTEX_ARRAY_SIZE (still the default)", size);
  glDrawArrays(GL_TRIANGLES, 0, 3); /* vertex array disabled: nothing is drawn */
  log_error("glDrawArrays with the vertex array disabled");
  return case_finish();
}
