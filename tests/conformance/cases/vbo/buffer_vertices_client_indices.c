/* Vertices in an array buffer, indices in client memory (no element array buffer bound), and a
 * colour array from client memory beside the buffered vertices. */
#define GL_GLEXT_PROTOTYPES
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  static const GLshort v[] = {4, 4, 60, 4, 60, 60, 4, 60, 32, 32};
  static const GLubyte c[] = {255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 0, 255, 255, 255};
  static const GLubyte idx[] = {0, 1, 4, 1, 2, 4, 2, 3, 4, 3, 0, 4};
  GLuint buf;
  glGenBuffers(1, &buf);
  glBindBuffer(GL_ARRAY_BUFFER, buf);
  glBufferData(GL_ARRAY_BUFFER, sizeof v, v, GL_STATIC_DRAW);
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(2, GL_SHORT, 0, 0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glEnableClientState(GL_COLOR_ARRAY);
  glColorPointer(3, GL_UNSIGNED_BYTE, 0, c);
  glDrawElements(GL_TRIANGLES, 12, GL_UNSIGNED_BYTE, idx);
  log_error("glDrawElements");
  GLint b;
  glGetIntegerv(GL_COLOR_ARRAY_BUFFER_BINDING, &b);
  log_int("GL_COLOR_ARRAY_BUFFER_BINDING", b);
  glDeleteBuffers(1, &buf);
  return case_finish();
}
