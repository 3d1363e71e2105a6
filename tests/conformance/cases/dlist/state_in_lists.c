/* State commands recorded in a list (shade model, enables, material, point size) replay in order.
 */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  GLuint l = glGenLists(1);
  glNewList(l, GL_COMPILE);
  glShadeModel(GL_FLAT);
  glPointSize(5);
  glEnable(GL_SCISSOR_TEST);
  glScissor(0, 0, 48, 64);
  glEndList();
  GLint v;
  glGetIntegerv(GL_SHADE_MODEL, &v);
  log_int("GL_SHADE_MODEL before the call", v);
  glCallList(l);
  glGetIntegerv(GL_SHADE_MODEL, &v);
  log_int("GL_SHADE_MODEL after the call", v);
  glBegin(GL_TRIANGLES);
  glColor3f(1, 0, 0);
  glVertex2f(2, 2);
  glColor3f(0, 1, 0);
  glVertex2f(62, 2);
  glColor3f(0, 0, 1);
  glVertex2f(32, 40);
  glEnd();
  glBegin(GL_POINTS);
  glColor3f(1, 1, 1);
  glVertex2f(32, 52);
  glVertex2f(52, 52);
  glEnd();
  return case_finish();
}
