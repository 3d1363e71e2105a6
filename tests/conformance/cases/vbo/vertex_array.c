/* Vertex positions from an array buffer: the pointer is an offset into the store. */
#define GL_GLEXT_PROTOTYPES
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  /* Two unused floats first, so that a non-zero offset is exercised. */
  static const GLfloat v[] = {-1, -1, 4, 4, 60, 8, 30, 60, 40, 40, 62, 50, 50, 62};
  GLuint buf;
  glGenBuffers(1, &buf);
  glBindBuffer(GL_ARRAY_BUFFER, buf);
  glBufferData(GL_ARRAY_BUFFER, sizeof v, v, GL_STATIC_DRAW);
  log_error("glBufferData");
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(2, GL_FLOAT, 0, (const GLvoid*)(2 * sizeof(GLfloat)));
  glColor3f(1, 0.5f, 0);
  glDrawArrays(GL_TRIANGLES, 0, 6);
  log_error("glDrawArrays from the buffer");
  GLint b;
  glGetIntegerv(GL_VERTEX_ARRAY_BUFFER_BINDING, &b);
  log_int("GL_VERTEX_ARRAY_BUFFER_BINDING == buf", b == (GLint)buf);
  GLvoid* p;
  glGetPointerv(GL_VERTEX_ARRAY_POINTER, &p);
  log_int("GL_VERTEX_ARRAY_POINTER (offset)", (GLint)(size_t)p);
  glDeleteBuffers(1, &buf);
  return case_finish();
}
