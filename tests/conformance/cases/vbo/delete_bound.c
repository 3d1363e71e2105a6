/* Deleting a bound buffer resets every binding to it in the context to 0: the array buffer
 * binding, the element array binding and the per-array bindings; other buffers stay bound. */
#define GL_GLEXT_PROTOTYPES
#include "case.h"

static void log_bindings(const char* what) {
  GLint b[5];
  glGetIntegerv(GL_ARRAY_BUFFER_BINDING, &b[0]);
  glGetIntegerv(GL_ELEMENT_ARRAY_BUFFER_BINDING, &b[1]);
  glGetIntegerv(GL_VERTEX_ARRAY_BUFFER_BINDING, &b[2]);
  glGetIntegerv(GL_COLOR_ARRAY_BUFFER_BINDING, &b[3]);
  glGetIntegerv(GL_NORMAL_ARRAY_BUFFER_BINDING, &b[4]);
  log_ints(what, 5, b);
}

int main(int argc, char** argv) {
  case_init(argc, argv, 8, 8);
  static const GLfloat data[12] = {0};
  GLuint buf[3];
  glGenBuffers(3, buf);
  log_int("names are 1, 2, 3", buf[0] == 1 && buf[1] == 2 && buf[2] == 3);
  glBindBuffer(GL_ARRAY_BUFFER, buf[0]);
  glBufferData(GL_ARRAY_BUFFER, sizeof data, data, GL_STATIC_DRAW);
  glVertexPointer(3, GL_FLOAT, 0, 0);
  glNormalPointer(GL_FLOAT, 0, 0);
  glBindBuffer(GL_ARRAY_BUFFER, buf[1]);
  glBufferData(GL_ARRAY_BUFFER, sizeof data, data, GL_STATIC_DRAW);
  glColorPointer(4, GL_FLOAT, 0, 0);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buf[0]);
  log_bindings("array, element, vertex, colour, normal");
  glDeleteBuffers(1, &buf[0]);
  log_error("glDeleteBuffers(bound)");
  log_bindings("after deleting buf[0]");
  log_int("glIsBuffer(buf[0])", glIsBuffer(buf[0]));
  glMapBuffer(GL_ARRAY_BUFFER, GL_WRITE_ONLY);
  glDeleteBuffers(1, &buf[1]);
  log_error("glDeleteBuffers(mapped)");
  log_bindings("after deleting buf[1]");
  glDeleteBuffers(3, buf);
  log_error("glDeleteBuffers of deleted and unused names");
  return case_finish();
}
