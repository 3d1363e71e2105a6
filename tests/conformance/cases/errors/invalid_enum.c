/* GL_INVALID_ENUM from every kind of enum parameter; the state stays as it was. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 8, 8);
  glEnable(0x1234);
  log_error("glEnable(0x1234)");
  glMatrixMode(GL_TEXTURE + 1);
  log_error("glMatrixMode(bad)");
  glShadeModel(GL_LINE);
  log_error("glShadeModel(GL_LINE)");
  glCullFace(GL_LEFT);
  log_error("glCullFace(GL_LEFT)");
  glFrontFace(GL_FRONT);
  log_error("glFrontFace(GL_FRONT)");
  glHint(GL_FOG, GL_NICEST);
  log_error("glHint(GL_FOG)");
  glHint(GL_LINE_SMOOTH_HINT, GL_LINE);
  log_error("glHint(mode GL_LINE)");
  GLint v = -7;
  glGetIntegerv(0x1234, &v);
  log_error("glGetIntegerv(0x1234)");
  log_int("value untouched", v);
  glGetString(0x1234);
  log_error("glGetString(0x1234)");
  glGetIntegerv(GL_SHADE_MODEL, &v);
  log_int("GL_SHADE_MODEL", v);
  glGetIntegerv(GL_MATRIX_MODE, &v);
  log_int("GL_MATRIX_MODE", v);
  return case_finish();
}
