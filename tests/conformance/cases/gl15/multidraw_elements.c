/* glMultiDrawElements from client memory with two index lists, in a display list too, and its
 * errors. */
#define GL_GLEXT_PROTOTYPES
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  static const GLfloat v[] = {2, 2, 30, 2, 30, 30, 2, 30, 34, 34, 62, 34, 62, 62, 34, 62};
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(2, GL_FLOAT, 0, v);
  static const GLushort a[] = {0, 1, 2};
  static const GLushort b[] = {4, 5, 6, 7};
  const GLvoid* lists[2] = {a, b};
  GLsizei count[2] = {3, 4};
  glColor3f(1, 0.5f, 0);
  glMultiDrawElements(GL_POLYGON, count, GL_UNSIGNED_SHORT, lists, 2);
  log_error("glMultiDrawElements");
  GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glColor3f(0, 0.5f, 1);
  glMultiDrawElements(GL_LINE_LOOP, count, GL_UNSIGNED_SHORT, lists, 2);
  glEndList();
  glCallList(list);
  log_error("the compiled glMultiDrawElements");
  glMultiDrawElements(GL_POLYGON, count, GL_FLOAT, lists, 2);
  log_error("glMultiDrawElements(type GL_FLOAT)");
  glMultiDrawElements(GL_POLYGON, count, GL_UNSIGNED_SHORT, lists, -2);
  log_error("glMultiDrawElements(primcount -2)");
  GLsizei bad[2] = {-3, 4};
  glMultiDrawElements(GL_POLYGON, bad, GL_UNSIGNED_SHORT, lists, 2);
  log_error("glMultiDrawElements(a count -3)");
  glDeleteLists(list, 1);
  return case_finish();
}
