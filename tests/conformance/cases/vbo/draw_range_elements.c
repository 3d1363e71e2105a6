/* glDrawRangeElements with buffered vertices and indices, and its errors. */
#define GL_GLEXT_PROTOTYPES
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  static const GLfloat v[] = {4, 4, 60, 4, 60, 60, 4, 60, 32, 32};
  static const GLubyte idx[] = {0, 1, 4, 1, 2, 4, 2, 3, 4};
  GLuint buf[2];
  glGenBuffers(2, buf);
  glBindBuffer(GL_ARRAY_BUFFER, buf[0]);
  glBufferData(GL_ARRAY_BUFFER, sizeof v, v, GL_STATIC_DRAW);
  glVertexPointer(2, GL_FLOAT, 0, 0);
  glEnableClientState(GL_VERTEX_ARRAY);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buf[1]);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof idx, idx, GL_STATIC_DRAW);
  glColor3f(1, 0.5f, 0.25f);
  glDrawRangeElements(GL_TRIANGLES, 0, 4, 6, GL_UNSIGNED_BYTE, 0);
  log_error("glDrawRangeElements(0, 4)");
  glColor3f(0.25f, 0.5f, 1);
  glDrawRangeElements(GL_TRIANGLES, 2, 4, 3, GL_UNSIGNED_BYTE, (const GLvoid*)6);
  log_error("glDrawRangeElements(2, 4) at offset 6");
  glDrawRangeElements(GL_TRIANGLES, 4, 0, 3, GL_UNSIGNED_BYTE, 0);
  log_error("glDrawRangeElements(end < start)");
  glDrawRangeElements(GL_TRIANGLES, 0, 4, -1, GL_UNSIGNED_BYTE, 0);
  log_error("glDrawRangeElements(count -1)");
  glDrawRangeElements(GL_TRIANGLES, 0, 4, 3, GL_FLOAT, 0);
  log_error("glDrawRangeElements(type GL_FLOAT)");
  glDrawRangeElements(GL_DEPTH_TEST, 0, 4, 3, GL_UNSIGNED_BYTE, 0);
  log_error("glDrawRangeElements(mode GL_DEPTH_TEST)");
  glDeleteBuffers(2, buf);
  return case_finish();
}
