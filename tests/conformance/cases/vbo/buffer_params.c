/* glGetBufferParameteriv: the initial state of a new buffer and the state after glBufferData
 * with each usage; glIsBuffer before and after the first bind. */
#define GL_GLEXT_PROTOTYPES
#include "case.h"

static void log_params(const char* what) {
  GLint size = -1, usage = -1, access = -1, mapped = -1;
  glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_SIZE, &size);
  glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_USAGE, &usage);
  glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_ACCESS, &access);
  glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_MAPPED, &mapped);
  GLint v[4] = {size, usage, access, mapped};
  log_ints(what, 4, v);
}

int main(int argc, char** argv) {
  case_init(argc, argv, 8, 8);
  GLuint buf[2];
  glGenBuffers(2, buf);
  log_int("glIsBuffer(generated, unbound)", glIsBuffer(buf[0]));
  log_int("glIsBuffer(0)", glIsBuffer(0));
  glBindBuffer(GL_ARRAY_BUFFER, buf[0]);
  log_int("glIsBuffer(bound)", glIsBuffer(buf[0]));
  log_params("new buffer: size usage access mapped");
  static const GLenum usages[] = {GL_STREAM_DRAW,  GL_STREAM_READ,  GL_STREAM_COPY,
                                  GL_STATIC_DRAW,  GL_STATIC_READ,  GL_STATIC_COPY,
                                  GL_DYNAMIC_DRAW, GL_DYNAMIC_READ, GL_DYNAMIC_COPY};
  for (int i = 0; i < 9; ++i) {
    glBufferData(GL_ARRAY_BUFFER, 16 + i, NULL, usages[i]);
    log_params("after glBufferData");
  }
  glMapBuffer(GL_ARRAY_BUFFER, GL_READ_ONLY);
  log_params("mapped GL_READ_ONLY");
  glBufferData(GL_ARRAY_BUFFER, 4, NULL, GL_STATIC_DRAW);
  log_error("glBufferData while mapped");
  log_params("after glBufferData on the mapped buffer");
  glBindBuffer(GL_ARRAY_BUFFER, 77);
  log_int("glIsBuffer(77) after binding an ungenerated name", glIsBuffer(77));
  log_error("after glBindBuffer(77)");
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  log_int("glIsBuffer(buf[1], never bound)", glIsBuffer(buf[1]));
  GLuint all[3] = {buf[0], buf[1], 77};
  glDeleteBuffers(3, all);
  log_int("glIsBuffer(deleted)", glIsBuffer(buf[0]));
  return case_finish();
}
