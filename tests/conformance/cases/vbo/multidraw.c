/* glMultiDrawArrays and glMultiDrawElements from buffers (indices in an element array buffer,
 * given as offsets). */
#define GL_GLEXT_PROTOTYPES
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  GLfloat v[16][2];
  for (int i = 0; i < 16; ++i) {
    /* Zigzag rows: consecutive vertices alternate between two heights. */
    v[i][0] = (float)((i % 8) / 2) * 19.0f + 3;
    v[i][1] = (float)(i % 2) * 19.0f + (float)(i / 8) * 38.0f + 3;
  }
  static const GLuint idx[] = {0, 1, 5, 4, 10, 11, 15, 14};
  GLuint buf[2];
  glGenBuffers(2, buf);
  glBindBuffer(GL_ARRAY_BUFFER, buf[0]);
  glBufferData(GL_ARRAY_BUFFER, sizeof v, v, GL_STATIC_DRAW);
  glVertexPointer(2, GL_FLOAT, 0, 0);
  glEnableClientState(GL_VERTEX_ARRAY);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buf[1]);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof idx, idx, GL_STATIC_DRAW);
  static const GLint first[] = {1, 8};
  static const GLsizei count[] = {3, 4};
  glColor3f(1, 1, 0);
  glMultiDrawArrays(GL_TRIANGLE_STRIP, first, count, 2);
  log_error("glMultiDrawArrays");
  static const GLsizei ecount[] = {4, 4};
  const GLvoid* offsets[] = {(const GLvoid*)0, (const GLvoid*)(4 * sizeof(GLuint))};
  glColor3f(0, 1, 1);
  glMultiDrawElements(GL_LINE_LOOP, ecount, GL_UNSIGNED_INT, offsets, 2);
  log_error("glMultiDrawElements");
  glDeleteBuffers(2, buf);
  return case_finish();
}
