/* A colour index array from a buffer: in RGBA mode indices are only current state, read back
 * through GL_CURRENT_INDEX after glArrayElement. */
#define GL_GLEXT_PROTOTYPES
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 16, 16);
  static const GLshort idx[] = {7, 11, 13, 42};
  GLuint buf;
  glGenBuffers(1, &buf);
  glBindBuffer(GL_ARRAY_BUFFER, buf);
  glBufferData(GL_ARRAY_BUFFER, sizeof idx, idx, GL_STATIC_DRAW);
  glIndexPointer(GL_SHORT, 0, 0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glEnableClientState(GL_INDEX_ARRAY);
  GLint b;
  glGetIntegerv(GL_INDEX_ARRAY_BUFFER_BINDING, &b);
  log_int("GL_INDEX_ARRAY_BUFFER_BINDING == buf", b == (GLint)buf);
  glBegin(GL_POINTS);
  glArrayElement(3);
  glEnd();
  GLint i;
  glGetIntegerv(GL_CURRENT_INDEX, &i);
  log_int("GL_CURRENT_INDEX after element 3", i);
  log_error("after the element");
  glDeleteBuffers(1, &buf);
  return case_finish();
}
