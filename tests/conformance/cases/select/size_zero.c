/* glSelectBuffer(0, buf) is a valid call (size >= 0); selection with it overflows at the first
 * hit and glRenderMode returns -1. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 16, 16);
  GLuint buf[4] = {7, 7, 7, 7};
  glSelectBuffer(0, buf);
  log_error("glSelectBuffer(0, buf)");
  glRenderMode(GL_SELECT);
  log_error("glRenderMode(GL_SELECT)");
  glBegin(GL_POINTS);
  glVertex2f(0, 0);
  glEnd();
  log_int("glRenderMode(GL_RENDER) with a hit", glRenderMode(GL_RENDER));
  glRenderMode(GL_SELECT);
  log_int("glRenderMode(GL_RENDER) without a hit", glRenderMode(GL_RENDER));
  log_ints("buffer untouched", 4, (const GLint*)buf);
  log_error("after selection");
  return case_finish();
}
