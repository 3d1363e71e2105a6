/* Each array keeps the buffer bound when its pointer was given, whatever is bound later: one
 * draw takes vertices from one buffer and colours from another. */
#define GL_GLEXT_PROTOTYPES
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  static const GLfloat v[] = {4, 4, 60, 4, 60, 60, 4, 60};
  static const GLfloat c[] = {1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 1};
  GLuint buf[3];
  glGenBuffers(3, buf);
  glBindBuffer(GL_ARRAY_BUFFER, buf[0]);
  glBufferData(GL_ARRAY_BUFFER, sizeof v, v, GL_STATIC_DRAW);
  glVertexPointer(2, GL_FLOAT, 0, 0);
  glBindBuffer(GL_ARRAY_BUFFER, buf[1]);
  glBufferData(GL_ARRAY_BUFFER, sizeof c, c, GL_STATIC_DRAW);
  glColorPointer(3, GL_FLOAT, 0, 0);
  glBindBuffer(GL_ARRAY_BUFFER, buf[2]); /* an empty buffer: no pointer refers to it */
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glDrawArrays(GL_QUADS, 0, 4);
  log_error("glDrawArrays");
  GLint b[3];
  glGetIntegerv(GL_VERTEX_ARRAY_BUFFER_BINDING, &b[0]);
  glGetIntegerv(GL_COLOR_ARRAY_BUFFER_BINDING, &b[1]);
  glGetIntegerv(GL_ARRAY_BUFFER_BINDING, &b[2]);
  log_int("vertex binding == buf[0]", b[0] == (GLint)buf[0]);
  log_int("colour binding == buf[1]", b[1] == (GLint)buf[1]);
  log_int("array binding == buf[2]", b[2] == (GLint)buf[2]);
  /* Binding 0 and setting the pointer again switches that array back to client memory. */
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  static const GLfloat v2[] = {20, 20, 44, 20, 44, 44, 20, 44};
  glVertexPointer(2, GL_FLOAT, 0, v2);
  glGetIntegerv(GL_VERTEX_ARRAY_BUFFER_BINDING, &b[0]);
  log_int("vertex binding after a client pointer", b[0]);
  glDisableClientState(GL_COLOR_ARRAY);
  glColor3f(0.5f, 0.5f, 0.5f);
  glDrawArrays(GL_QUADS, 0, 4);
  log_error("glDrawArrays from client memory");
  glDeleteBuffers(3, buf);
  return case_finish();
}
