/* A draw from buffers compiled into a display list reads the buffers at compile time: changing
 * the store afterwards does not change what the list draws. */
#define GL_GLEXT_PROTOTYPES
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  static const GLfloat v[] = {4, 4, 28, 4, 16, 28};
  static const GLushort idx[] = {0, 1, 2};
  GLuint buf[2];
  glGenBuffers(2, buf);
  glBindBuffer(GL_ARRAY_BUFFER, buf[0]);
  glBufferData(GL_ARRAY_BUFFER, sizeof v, v, GL_DYNAMIC_DRAW);
  glVertexPointer(2, GL_FLOAT, 0, 0);
  glEnableClientState(GL_VERTEX_ARRAY);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buf[1]);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof idx, idx, GL_STATIC_DRAW);
  GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glColor3f(1, 0, 0);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glTranslatef(32, 0, 0);
  glColor3f(0, 1, 0);
  glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_SHORT, 0);
  glEndList();
  log_error("compiling");
  /* New vertices: the list keeps the old ones. */
  static const GLfloat w[] = {4, 36, 28, 36, 16, 60};
  glBufferSubData(GL_ARRAY_BUFFER, 0, sizeof w, w);
  glCallList(list);
  glLoadIdentity();
  glColor3f(0, 0, 1);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  log_error("after the list and the draw");
  glDeleteLists(list, 1);
  glDeleteBuffers(2, buf);
  return case_finish();
}
