/* GL_INVALID_VALUE for out-of-range numbers; the state stays as it was. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 8, 8);
  glViewport(0, 0, -1, 4);
  log_error("glViewport(width -1)");
  GLint vp[4];
  glGetIntegerv(GL_VIEWPORT, vp);
  log_ints("GL_VIEWPORT", 4, vp);
  glLineWidth(-2);
  log_error("glLineWidth(-2)");
  glPointSize(0);
  log_error("glPointSize(0)");
  glFrustum(-1, 1, -1, 1, 0, 10);
  log_error("glFrustum(near 0)");
  glFrustum(-1, 1, -1, 1, 2, 1);
  log_error("glFrustum(far < near)");
  glOrtho(1, 1, -1, 1, -1, 1);
  log_error("glOrtho(left == right)");
  glGenLists(-1);
  log_error("glGenLists(-1)");
  glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, -1);
  log_error("GL_SPOT_EXPONENT -1");
  glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 180.5f);
  log_error("GL_SPOT_CUTOFF 180.5");
  glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 180);
  log_error("GL_SPOT_CUTOFF 180 (allowed)");
  GLfloat m[16];
  glGetFloatv(GL_PROJECTION_MATRIX, m);
  log_floats("GL_PROJECTION_MATRIX (identity)", 16, m);
  return case_finish();
}
