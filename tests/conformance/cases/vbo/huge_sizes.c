/* A store larger than any machine's memory is GL_OUT_OF_MEMORY; the buffer stays usable. */
#define GL_GLEXT_PROTOTYPES
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 8, 8);
  GLuint buf;
  glGenBuffers(1, &buf);
  glBindBuffer(GL_ARRAY_BUFFER, buf);
  glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)1 << 62, NULL, GL_STATIC_DRAW);
  log_error("glBufferData(2^62 bytes)");
  static const GLubyte b[4] = {1, 2, 3, 4};
  glBufferData(GL_ARRAY_BUFFER, 4, b, GL_STATIC_DRAW);
  log_error("glBufferData(4 bytes) after it");
  GLint size;
  glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_SIZE, &size);
  log_int("GL_BUFFER_SIZE", size);
  glBufferSubData(GL_ARRAY_BUFFER, (GLintptr)1 << 62, 4, b);
  log_error("glBufferSubData(offset 2^62)");
  glBufferSubData(GL_ARRAY_BUFFER, 2, ((GLsizeiptr)1 << 62) - 1, b);
  log_error("glBufferSubData(size 2^62 - 1)");
  glDeleteBuffers(1, &buf);
  return case_finish();
}
