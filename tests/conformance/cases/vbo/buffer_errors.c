/* The errors of the buffer object commands; the state after each is unchanged. */
#define GL_GLEXT_PROTOTYPES
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 8, 8);
  GLubyte bytes[16] = {0};
  GLint v = -1;
  glGenBuffers(-1, NULL);
  log_error("glGenBuffers(-1)");
  glDeleteBuffers(-1, NULL);
  log_error("glDeleteBuffers(-1)");
  glBindBuffer(GL_TEXTURE_2D, 1);
  log_error("glBindBuffer(GL_TEXTURE_2D)");
  glBufferData(GL_ARRAY_BUFFER, 16, bytes, GL_STATIC_DRAW);
  log_error("glBufferData with no buffer bound");
  glBufferSubData(GL_ARRAY_BUFFER, 0, 4, bytes);
  log_error("glBufferSubData with no buffer bound");
  glMapBuffer(GL_ARRAY_BUFFER, GL_READ_ONLY);
  log_error("glMapBuffer with no buffer bound");
  log_int("glUnmapBuffer with no buffer bound", glUnmapBuffer(GL_ARRAY_BUFFER));
  log_error("glUnmapBuffer with no buffer bound");
  glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_SIZE, &v);
  log_error("glGetBufferParameteriv with no buffer bound");

  GLuint buf;
  glGenBuffers(1, &buf);
  glBindBuffer(GL_ARRAY_BUFFER, buf);
  glBufferData(GL_TEXTURE_2D, 16, bytes, GL_STATIC_DRAW);
  log_error("glBufferData(GL_TEXTURE_2D)");
  glBufferData(GL_ARRAY_BUFFER, -1, bytes, GL_STATIC_DRAW);
  log_error("glBufferData(size -1)");
  glBufferData(GL_ARRAY_BUFFER, 16, bytes, GL_DRAW_BUFFER);
  log_error("glBufferData(usage GL_DRAW_BUFFER)");
  glBufferData(GL_ARRAY_BUFFER, 16, bytes, GL_STATIC_DRAW);
  log_error("glBufferData(16)");
  glBufferSubData(GL_ARRAY_BUFFER, -1, 4, bytes);
  log_error("glBufferSubData(offset -1)");
  glBufferSubData(GL_ARRAY_BUFFER, 0, -4, bytes);
  log_error("glBufferSubData(size -4)");
  glBufferSubData(GL_ARRAY_BUFFER, 12, 8, bytes);
  log_error("glBufferSubData past the end");
  glBufferSubData(GL_ARRAY_BUFFER, 16, 0, bytes);
  log_error("glBufferSubData(offset 16, size 0)");
  glGetBufferSubData(GL_ARRAY_BUFFER, 8, 9, bytes);
  log_error("glGetBufferSubData past the end");
  glMapBuffer(GL_ARRAY_BUFFER, GL_STATIC_DRAW);
  log_error("glMapBuffer(access GL_STATIC_DRAW)");
  glMapBuffer(GL_TEXTURE_2D, GL_READ_ONLY);
  log_error("glMapBuffer(GL_TEXTURE_2D)");
  log_int("glUnmapBuffer of an unmapped buffer", glUnmapBuffer(GL_ARRAY_BUFFER));
  log_error("glUnmapBuffer of an unmapped buffer");
  glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_TEXTURE_2D, &v);
  log_error("glGetBufferParameteriv(pname GL_TEXTURE_2D)");
  glGetBufferParameteriv(GL_TEXTURE_2D, GL_BUFFER_SIZE, &v);
  log_error("glGetBufferParameteriv(target GL_TEXTURE_2D)");
  GLvoid* p = NULL;
  glGetBufferPointerv(GL_ARRAY_BUFFER, GL_BUFFER_SIZE, &p);
  log_error("glGetBufferPointerv(pname GL_BUFFER_SIZE)");

  void* m = glMapBuffer(GL_ARRAY_BUFFER, GL_READ_ONLY);
  log_int("first glMapBuffer non-null", m != NULL);
  log_int("second glMapBuffer is null", glMapBuffer(GL_ARRAY_BUFFER, GL_READ_ONLY) == NULL);
  log_error("glMapBuffer twice");
  glBufferSubData(GL_ARRAY_BUFFER, 0, 4, bytes);
  log_error("glBufferSubData while mapped");
  glGetBufferSubData(GL_ARRAY_BUFFER, 0, 4, bytes);
  log_error("glGetBufferSubData while mapped");
  log_int("glUnmapBuffer", glUnmapBuffer(GL_ARRAY_BUFFER));

  glBegin(GL_POINTS);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glEnd();
  log_error("glBindBuffer inside glBegin/glEnd");
  glGetIntegerv(GL_ARRAY_BUFFER_BINDING, &v);
  log_int("GL_ARRAY_BUFFER_BINDING == buf", v == (GLint)buf);
  glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_SIZE, &v);
  log_int("GL_BUFFER_SIZE", v);
  glDeleteBuffers(1, &buf);
  return case_finish();
}
