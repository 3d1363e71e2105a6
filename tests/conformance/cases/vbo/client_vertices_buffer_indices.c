/* Vertices in client memory, indices in an element array buffer: each source is chosen on its
 * own. */
#define GL_GLEXT_PROTOTYPES
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  static const GLfloat v[] = {4, 4, 60, 4, 60, 60, 4, 60, 32, 32};
  static const GLushort idx[] = {0, 1, 4, 2, 3, 4};
  GLuint buf;
  glGenBuffers(1, &buf);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buf);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof idx, idx, GL_STATIC_DRAW);
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(2, GL_FLOAT, 0, v);
  glColor3f(0, 1, 1);
  glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_SHORT, 0);
  log_error("glDrawElements");
  GLint b;
  glGetIntegerv(GL_VERTEX_ARRAY_BUFFER_BINDING, &b);
  log_int("GL_VERTEX_ARRAY_BUFFER_BINDING", b);
  glDeleteBuffers(1, &buf);
  return case_finish();
}
