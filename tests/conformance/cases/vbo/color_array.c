/* Smooth colours from an array buffer, unsigned bytes (normalized) and floats, with strides. */
#define GL_GLEXT_PROTOTYPES
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  static const GLfloat v[] = {2, 2, 30, 2, 16, 60, 34, 2, 62, 2, 48, 60};
  /* Bytes: RGBA with 4 padding bytes between colours (stride 8). */
  static const GLubyte cb[] = {255, 0, 0, 255, 9, 9, 9,   9,   0, 255, 0, 255,
                               9,   9, 9, 9,   0, 0, 255, 255, 9, 9,   9, 9};
  static const GLfloat cf[] = {1, 1, 0, 0, 1, 1, 1, 0, 1};
  GLuint buf;
  glGenBuffers(1, &buf);
  glBindBuffer(GL_ARRAY_BUFFER, buf);
  glBufferData(GL_ARRAY_BUFFER, sizeof v + sizeof cb + sizeof cf, NULL, GL_DYNAMIC_DRAW);
  glBufferSubData(GL_ARRAY_BUFFER, 0, sizeof v, v);
  glBufferSubData(GL_ARRAY_BUFFER, sizeof v, sizeof cb, cb);
  glBufferSubData(GL_ARRAY_BUFFER, sizeof v + sizeof cb, sizeof cf, cf);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glVertexPointer(2, GL_FLOAT, 0, 0);
  glColorPointer(4, GL_UNSIGNED_BYTE, 8, (const GLvoid*)sizeof v);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  /* Colours of the second triangle: element 3..5 of a pointer 3 elements before the floats. */
  glColorPointer(3, GL_FLOAT, 0, (const GLvoid*)(sizeof v + sizeof cb - 3 * 3 * sizeof(GLfloat)));
  glDrawArrays(GL_TRIANGLES, 3, 3);
  log_error("after the draws");
  GLint b;
  glGetIntegerv(GL_COLOR_ARRAY_BUFFER_BINDING, &b);
  log_int("GL_COLOR_ARRAY_BUFFER_BINDING == buf", b == (GLint)buf);
  glDeleteBuffers(1, &buf);
  return case_finish();
}
