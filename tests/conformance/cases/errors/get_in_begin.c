/* Queries and state calls between glBegin and glEnd: GL_INVALID_OPERATION, no effect. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 8, 8);
  GLfloat c[4] = {9, 9, 9, 9};
  glBegin(GL_TRIANGLES);
  glGetFloatv(GL_CURRENT_COLOR, c);
  glEnd();
  log_error("glGetFloatv inside glBegin");
  log_floats("untouched", 4, c);
  glBegin(GL_LINES);
  glEnable(GL_CULL_FACE);
  glEnd();
  log_error("glEnable inside glBegin");
  log_int("glIsEnabled(GL_CULL_FACE)", glIsEnabled(GL_CULL_FACE));
  glBegin(GL_LINES);
  glMatrixMode(GL_PROJECTION);
  glEnd();
  log_error("glMatrixMode inside glBegin");
  glBegin(GL_POINTS);
  glNewList(1, GL_COMPILE);
  glEnd();
  log_error("glNewList inside glBegin");
  glBegin(GL_POINTS);
  glColor3f(1, 0, 0);
  glMaterialf(GL_FRONT, GL_SHININESS, 10);
  glCallList(7);
  glEnd();
  log_error("glColor, glMaterial and glCallList inside glBegin (allowed)");
  return case_finish();
}
