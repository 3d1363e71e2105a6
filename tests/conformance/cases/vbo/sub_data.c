/* glBufferSubData replaces part of a store between two draws; the rest is kept. */
#define GL_GLEXT_PROTOTYPES
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  static const GLfloat v[] = {2, 2, 30, 2, 16, 30, 34, 2, 62, 2, 48, 30};
  GLuint buf;
  glGenBuffers(1, &buf);
  glBindBuffer(GL_ARRAY_BUFFER, buf);
  glBufferData(GL_ARRAY_BUFFER, sizeof v, v, GL_DYNAMIC_DRAW);
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(2, GL_FLOAT, 0, 0);
  glColor3f(0, 0, 1);
  glDrawArrays(GL_TRIANGLES, 0, 6);
  /* Move the second triangle's apex up and the first triangle's base right. */
  static const GLfloat apex[] = {48, 62};
  glBufferSubData(GL_ARRAY_BUFFER, 10 * sizeof(GLfloat), sizeof apex, apex);
  static const GLfloat base[] = {10, 34, 30, 34};
  glBufferSubData(GL_ARRAY_BUFFER, 0, sizeof base, base);
  log_error("glBufferSubData");
  glColor3f(1, 1, 0);
  glDrawArrays(GL_TRIANGLES, 0, 6);
  log_error("after the draws");
  glDeleteBuffers(1, &buf);
  return case_finish();
}
