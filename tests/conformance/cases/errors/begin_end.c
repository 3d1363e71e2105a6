/* Commands not allowed between glBegin and glEnd give GL_INVALID_OPERATION and are ignored. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 32, 32);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  glBegin(GL_TRIANGLES);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnd();
  log_error("glClear inside glBegin");
  glBegin(GL_POINTS);
  glBegin(GL_POINTS);
  glEnd();
  log_error("nested glBegin");
  glEnd();
  log_error("glEnd without glBegin");
  glBegin(GL_POINTS);
  glShadeModel(GL_FLAT);
  glEnd();
  log_error("glShadeModel inside glBegin");
  GLint v;
  glGetIntegerv(GL_SHADE_MODEL, &v);
  log_int("GL_SHADE_MODEL", v);
  glBegin(0x1234); /* not GL_POLYGON + 1: that is GL_LINES_ADJACENCY in GL 3.2 */
  log_error("glBegin(0x1234)");
  glBegin(GL_TRIANGLES); /* colour, normal and vertex are allowed */
  glColor3f(1, 1, 1);
  glNormal3f(0, 0, 1);
  glVertex2f(2, 2);
  glVertex2f(30, 2);
  glVertex2f(16, 30);
  glEnd();
  log_error("a valid glBegin/glEnd");
  return case_finish();
}
