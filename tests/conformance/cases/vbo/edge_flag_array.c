/* Edge flags from an array buffer: a polygon drawn in GL_LINE mode without its flagged edges. */
#define GL_GLEXT_PROTOTYPES
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  static const GLfloat v[] = {8.5f, 8.5f, 56.5f, 8.5f, 56.5f, 56.5f, 32.5f, 40.5f, 8.5f, 56.5f};
  static const GLboolean e[] = {GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE, GL_TRUE};
  GLuint buf[2];
  glGenBuffers(2, buf);
  glBindBuffer(GL_ARRAY_BUFFER, buf[0]);
  glBufferData(GL_ARRAY_BUFFER, sizeof v, v, GL_STATIC_DRAW);
  glVertexPointer(2, GL_FLOAT, 0, 0);
  glBindBuffer(GL_ARRAY_BUFFER, buf[1]);
  glBufferData(GL_ARRAY_BUFFER, sizeof e, e, GL_STATIC_DRAW);
  glEdgeFlagPointer(0, 0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_EDGE_FLAG_ARRAY);
  glColor3f(1, 1, 1);
  glDrawArrays(GL_POLYGON, 0, 5);
  log_error("glDrawArrays");
  GLint b;
  glGetIntegerv(GL_EDGE_FLAG_ARRAY_BUFFER_BINDING, &b);
  log_int("GL_EDGE_FLAG_ARRAY_BUFFER_BINDING == buf[1]", b == (GLint)buf[1]);
  glBegin(GL_POINTS);
  glArrayElement(1);
  glEnd();
  GLboolean flag;
  glGetBooleanv(GL_EDGE_FLAG, &flag);
  log_int("GL_EDGE_FLAG after element 1", flag);
  glDeleteBuffers(2, buf);
  return case_finish();
}
