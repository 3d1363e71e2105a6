/* Stack depths 32/2, STACK_OVERFLOW and STACK_UNDERFLOW leave the matrix unchanged. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 8, 8);
  GLint d;
  glGetIntegerv(GL_MAX_MODELVIEW_STACK_DEPTH, &d);
  log_int("GL_MAX_MODELVIEW_STACK_DEPTH >= 32", d >= 32);
  glGetIntegerv(GL_MAX_PROJECTION_STACK_DEPTH, &d);
  log_int("GL_MAX_PROJECTION_STACK_DEPTH >= 2", d >= 2);
  glGetIntegerv(GL_MAX_MODELVIEW_STACK_DEPTH, &d);
  for (int i = 1; i < d; ++i) glPushMatrix();
  log_error("after filling the modelview stack");
  glTranslatef(1, 2, 3);
  glPushMatrix();
  log_error("one push too many");
  GLint depth;
  glGetIntegerv(GL_MODELVIEW_STACK_DEPTH, &depth);
  log_int("GL_MODELVIEW_STACK_DEPTH is the maximum", depth == d);
  GLfloat m[16];
  glGetFloatv(GL_MODELVIEW_MATRIX, m);
  log_floats("top after the failed push", 16, m);
  for (int i = 1; i < d; ++i) glPopMatrix();
  glPopMatrix();
  log_error("one pop too many");
  glGetIntegerv(GL_MODELVIEW_STACK_DEPTH, &depth);
  log_int("GL_MODELVIEW_STACK_DEPTH", depth);
  glMatrixMode(GL_PROJECTION);
  glPopMatrix();
  log_error("projection pop at depth 1");
  return case_finish();
}
