/* glGetBufferSubData reads back what glBufferData and glBufferSubData stored, at offsets. */
#define GL_GLEXT_PROTOTYPES
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 8, 8);
  GLubyte data[32];
  for (int i = 0; i < 32; ++i) data[i] = (GLubyte)(i * 7 + 1);
  GLuint buf;
  glGenBuffers(1, &buf);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buf);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof data, data, GL_STATIC_READ);
  static const GLubyte patch[] = {200, 201, 202};
  glBufferSubData(GL_ELEMENT_ARRAY_BUFFER, 30, 2, patch);
  glBufferSubData(GL_ELEMENT_ARRAY_BUFFER, 0, 1, patch + 2);
  GLubyte out[32] = {0};
  glGetBufferSubData(GL_ELEMENT_ARRAY_BUFFER, 0, 32, out);
  log_bytes("whole store", 32, out);
  GLubyte part[5] = {0};
  glGetBufferSubData(GL_ELEMENT_ARRAY_BUFFER, 27, 5, part);
  log_bytes("bytes 27..31", 5, part);
  glGetBufferSubData(GL_ELEMENT_ARRAY_BUFFER, 32, 0, part);
  log_error("glGetBufferSubData(offset 32, size 0)");
  glGetBufferSubData(GL_ELEMENT_ARRAY_BUFFER, 28, 5, part);
  log_error("glGetBufferSubData past the end");
  log_bytes("unchanged after the error", 5, part);
  glDeleteBuffers(1, &buf);
  return case_finish();
}
