/* The same state read as boolean, integer, float and double (GL 1.5 section 6.1.2 conversions). */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 8, 8);
  glColor4f(0.5f, -0.25f, 1, 0.125f);
  glLineWidth(2.6f);
  glDepthRange(0.25, 1);
  GLint i[4];
  GLboolean b[4];
  GLdouble d[4];
  glGetIntegerv(GL_CURRENT_COLOR, i);
  log_ints("GL_CURRENT_COLOR as integers (colour mapping)", 4, i);
  glGetBooleanv(GL_CURRENT_COLOR, b);
  log_bytes("GL_CURRENT_COLOR as booleans", 4, b);
  glGetDoublev(GL_CURRENT_COLOR, d);
  log_doubles("GL_CURRENT_COLOR as doubles", 4, d);
  glGetIntegerv(GL_LINE_WIDTH, i);
  log_int("GL_LINE_WIDTH 2.6 as an integer (rounded)", i[0]);
  glGetIntegerv(GL_DEPTH_RANGE, i);
  log_ints("GL_DEPTH_RANGE as integers", 2, i);
  GLfloat f;
  glGetFloatv(GL_SHADE_MODEL, &f);
  log_float("GL_SHADE_MODEL as a float", f);
  glGetBooleanv(GL_LINE_WIDTH, b);
  log_int("GL_LINE_WIDTH as a boolean", b[0]);
  return case_finish();
}
