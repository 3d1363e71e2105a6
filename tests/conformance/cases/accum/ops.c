/* Every glAccum operation: LOAD, ACCUM, MULT, ADD, RETURN, read back through RETURN and
 * glReadPixels; errors of a bad op. */
#include "case.h"

static void readLog(const char* what) {
  GLubyte px[8];
  glReadPixels(8, 8, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
  glReadPixels(40, 40, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px + 4);
  log_bytes(what, 8, px);
}

int main(int argc, char** argv) {
  case_init_ext(argc, argv, 64, 64, OSMESA_RGBA, GL_UNSIGNED_BYTE, 0, 0, 16);
  case_pixel_projection();
  GLint bits;
  glGetIntegerv(GL_ACCUM_RED_BITS, &bits);
  log_int("GL_ACCUM_RED_BITS > 0", bits > 0);
  glClearAccum(0.1f, 0.2f, 0.3f, 0.4f);
  glClear(GL_ACCUM_BUFFER_BIT);
  glAccum(GL_RETURN, 1.0f);
  readLog("RETURN of the clear value");
  glClear(GL_COLOR_BUFFER_BIT);
  glColor4f(0.8f, 0.4f, 0.2f, 1);
  glRectf(0, 0, 32, 32);
  glColor4f(0.2f, 0.6f, 1, 0.5f);
  glRectf(32, 32, 64, 64);
  glAccum(GL_LOAD, 0.5f);
  glAccum(GL_RETURN, 1.0f);
  readLog("LOAD 0.5");
  glAccum(GL_ACCUM, 0.25f);
  glAccum(GL_RETURN, 1.0f);
  readLog("ACCUM 0.25");
  glAccum(GL_MULT, 0.5f);
  glAccum(GL_RETURN, 1.0f);
  readLog("MULT 0.5");
  glAccum(GL_ADD, 0.125f);
  glAccum(GL_RETURN, 1.0f);
  readLog("ADD 0.125");
  glAccum(GL_RETURN, 4.0f);
  readLog("RETURN 4 (clamped)");
  glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE);
  glClear(GL_COLOR_BUFFER_BIT);
  glAccum(GL_RETURN, 0.5f);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  readLog("RETURN 0.5 with colour mask R,B");
  glAccum(GL_ACCUM + 10, 1.0f);
  log_error("glAccum(bad op)");
  GLfloat c[4];
  glGetFloatv(GL_ACCUM_CLEAR_VALUE, c);
  log_floats("GL_ACCUM_CLEAR_VALUE", 4, c);
  return case_finish();
}
