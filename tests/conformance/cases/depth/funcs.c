/* Each of the eight depth functions in its own column: a ramp drawn over a z = 0 quad. */
#include "case.h"

int main(int argc, char** argv) {
  static const GLenum funcs[8] = {GL_NEVER,   GL_LESS,     GL_EQUAL,  GL_LEQUAL,
                                  GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS};
  case_init(argc, argv, 128, 64);
  glMatrixMode(GL_PROJECTION);
  glOrtho(0, 128, 0, 64, -1, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glColor3f(0.3f, 0.3f, 0.3f);
  glRectf(0, 0, 128, 64); /* z = 0, window depth 0.5 */
  for (int i = 0; i < 8; ++i) {
    glDepthFunc(funcs[i]);
    glBegin(GL_QUADS); /* z from -1 (bottom) to 1 (top): ortho maps z to -z */
    glColor3f(1, 0.5f, 0);
    glVertex3f((float)i * 16 + 2, 0, 1);
    glColor3f(1, 0.5f, 0);
    glVertex3f((float)i * 16 + 14, 0, 1);
    glColor3f(0, 0.5f, 1);
    glVertex3f((float)i * 16 + 14, 64, -1);
    glColor3f(0, 0.5f, 1);
    glVertex3f((float)i * 16 + 2, 64, -1);
    glEnd();
    /* GL_EQUAL only where the ramp hits 0.5 exactly: a row at most, often none. */
  }
  glDepthFunc(GL_LESS);
  glRectf(0, 0, 0, 0);
  GLint f;
  glGetIntegerv(GL_DEPTH_FUNC, &f);
  log_int("GL_DEPTH_FUNC", f);
  glDepthFunc(GL_RGBA);
  log_error("glDepthFunc(GL_RGBA)");
  return case_finish();
}
