/* glDrawElements with indices from an element array buffer, one band per index type (unsigned
 * byte, short, int), each list at an offset into the store; vertices and colours interleaved in
 * an array buffer. */
#define GL_GLEXT_PROTOTYPES
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  GLfloat v[16][5]; /* x, y, r, g, b: a 4x4 grid */
  for (int i = 0; i < 16; ++i) {
    v[i][0] = (float)(i % 4) * 19.0f + 3;
    v[i][1] = (float)(i / 4) * 19.0f + 3;
    v[i][2] = (float)(i & 1);
    v[i][3] = (float)((i >> 1) & 1);
    v[i][4] = (float)((i >> 2) & 1);
  }
  /* Each band: a quad strip along one row of the grid, after two unused indices. */
  static const GLubyte ub[] = {99, 99, 0, 4, 1, 5, 2, 6, 3, 7};
  static const GLushort us[] = {99, 99, 4, 8, 5, 9, 6, 10, 7, 11};
  static const GLuint ui[] = {99, 99, 8, 12, 9, 13, 10, 14, 11, 15};
  GLuint buf[2];
  glGenBuffers(2, buf);
  glBindBuffer(GL_ARRAY_BUFFER, buf[0]);
  glBufferData(GL_ARRAY_BUFFER, sizeof v, v, GL_STATIC_DRAW);
  glVertexPointer(2, GL_FLOAT, 5 * sizeof(GLfloat), 0);
  glColorPointer(3, GL_FLOAT, 5 * sizeof(GLfloat), (const GLvoid*)(2 * sizeof(GLfloat)));
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buf[1]);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, 32 + sizeof ui, NULL, GL_STATIC_DRAW);
  glBufferSubData(GL_ELEMENT_ARRAY_BUFFER, 0, sizeof ub, ub);
  glBufferSubData(GL_ELEMENT_ARRAY_BUFFER, 12, sizeof us, us);
  glBufferSubData(GL_ELEMENT_ARRAY_BUFFER, 32, sizeof ui, ui);
  glDrawElements(GL_QUAD_STRIP, 8, GL_UNSIGNED_BYTE, (const GLvoid*)2);
  log_error("GL_UNSIGNED_BYTE");
  glDrawElements(GL_QUAD_STRIP, 8, GL_UNSIGNED_SHORT, (const GLvoid*)(12 + 2 * sizeof(GLushort)));
  log_error("GL_UNSIGNED_SHORT");
  glDrawElements(GL_QUAD_STRIP, 8, GL_UNSIGNED_INT, (const GLvoid*)(32 + 2 * sizeof(GLuint)));
  log_error("GL_UNSIGNED_INT");
  GLint b;
  glGetIntegerv(GL_ELEMENT_ARRAY_BUFFER_BINDING, &b);
  log_int("GL_ELEMENT_ARRAY_BUFFER_BINDING == buf[1]", b == (GLint)buf[1]);
  glDeleteBuffers(2, buf);
  return case_finish();
}
