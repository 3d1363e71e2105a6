/* The eight alpha functions (columns) over an alpha ramp (bottom 0, top 1), ref 0.5. */
#include "case.h"

int main(int argc, char** argv) {
  static const GLenum funcs[8] = {GL_NEVER,   GL_LESS,     GL_EQUAL,  GL_LEQUAL,
                                  GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS};
  case_init(argc, argv, 128, 64);
  case_pixel_projection();
  glClearColor(0.1f, 0.1f, 0.3f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_ALPHA_TEST);
  for (int i = 0; i < 8; ++i) {
    glAlphaFunc(funcs[i], 0.5f);
    glBegin(GL_QUADS);
    glColor4f(1, 0.6f, 0, 0);
    glVertex2f((float)i * 16 + 2, 0);
    glVertex2f((float)i * 16 + 14, 0);
    glColor4f(1, 0.6f, 0, 1);
    glVertex2f((float)i * 16 + 14, 64);
    glVertex2f((float)i * 16 + 2, 64);
    glEnd();
  }
  /* exact comparisons at 0.5 on flat quads */
  glAlphaFunc(GL_EQUAL, 0.5f);
  glColor4f(0, 1, 0, 0.5f);
  glRectf(0, 60, 8, 64);
  GLint f;
  GLfloat ref;
  glGetIntegerv(GL_ALPHA_TEST_FUNC, &f);
  glGetFloatv(GL_ALPHA_TEST_REF, &ref);
  log_int("GL_ALPHA_TEST_FUNC", f);
  log_float("GL_ALPHA_TEST_REF", ref);
  glAlphaFunc(GL_GREATER, 2.0f);
  glGetFloatv(GL_ALPHA_TEST_REF, &ref);
  log_float("GL_ALPHA_TEST_REF after 2.0", ref);
  glAlphaFunc(GL_ZERO, 0);
  log_error("glAlphaFunc(GL_ZERO)");
  GLboolean on;
  glGetBooleanv(GL_ALPHA_TEST, &on);
  log_int("GL_ALPHA_TEST", on);
  return case_finish();
}
