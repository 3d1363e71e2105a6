/* Drawing from a mapped buffer is GL_INVALID_OPERATION and draws nothing, for vertex data and for
 * indices; after the unmap the same draws work. */
#define GL_GLEXT_PROTOTYPES
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  static const GLfloat v[] = {4, 4, 60, 4, 32, 60};
  static const GLubyte idx[] = {0, 1, 2};
  GLuint buf[2];
  glGenBuffers(2, buf);
  glBindBuffer(GL_ARRAY_BUFFER, buf[0]);
  glBufferData(GL_ARRAY_BUFFER, sizeof v, v, GL_STATIC_DRAW);
  glVertexPointer(2, GL_FLOAT, 0, 0);
  glEnableClientState(GL_VERTEX_ARRAY);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buf[1]);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof idx, idx, GL_STATIC_DRAW);

  glColor3f(1, 0, 0);
  glMapBuffer(GL_ARRAY_BUFFER, GL_READ_ONLY);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  log_error("glDrawArrays, vertex buffer mapped");
  glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_BYTE, 0);
  log_error("glDrawElements, vertex buffer mapped");
  glUnmapBuffer(GL_ARRAY_BUFFER);
  glMapBuffer(GL_ELEMENT_ARRAY_BUFFER, GL_READ_ONLY);
  glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_BYTE, 0);
  log_error("glDrawElements, element buffer mapped");
  glUnmapBuffer(GL_ELEMENT_ARRAY_BUFFER);
  glColor3f(0, 1, 0);
  glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_BYTE, 0);
  log_error("glDrawElements after the unmaps");
  GLubyte px[4];
  glReadPixels(32, 20, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
  log_bytes("centre pixel", 4, px);
  glDeleteBuffers(2, buf);
  return case_finish();
}
