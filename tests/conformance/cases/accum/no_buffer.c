/* glAccum without an accumulation buffer is GL_INVALID_OPERATION; inside Begin/End
 * GL_INVALID_OPERATION; the clear value is clamped to [-1,1]. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 16, 16);
  GLint bits;
  glGetIntegerv(GL_ACCUM_RED_BITS, &bits);
  log_int("GL_ACCUM_RED_BITS", bits);
  glAccum(GL_ACCUM, 1.0f);
  log_error("glAccum without a buffer");
  glAccum(GL_RGB, 1.0f);
  log_error("glAccum(GL_RGB) without a buffer");
  glBegin(GL_POINTS);
  glAccum(GL_LOAD, 1.0f);
  glEnd();
  log_error("glAccum inside Begin/End");
  glClearAccum(-2, 0.5f, 3, -0.25f);
  GLfloat c[4];
  glGetFloatv(GL_ACCUM_CLEAR_VALUE, c);
  log_floats("GL_ACCUM_CLEAR_VALUE", 4, c);
  glClear(GL_ACCUM_BUFFER_BIT);
  log_error("glClear(GL_ACCUM_BUFFER_BIT) without a buffer");
  return case_finish();
}
