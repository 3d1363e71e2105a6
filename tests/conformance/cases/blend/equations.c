/* The five blend equations (columns) with two factor pairs (rows), over a ramp. */
#include "case.h"

int main(int argc, char** argv) {
  static const GLenum eqs[5] = {GL_FUNC_ADD, GL_FUNC_SUBTRACT, GL_FUNC_REVERSE_SUBTRACT, GL_MIN,
                                GL_MAX};
  case_init(argc, argv, 100, 64);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  glBegin(GL_QUADS); /* destination: a horizontal ramp */
  glColor4f(0, 0.2f, 1, 1);
  glVertex2f(0, 0);
  glColor4f(1, 0.8f, 0, 0);
  glVertex2f(100, 0);
  glVertex2f(100, 64);
  glColor4f(0, 0.2f, 1, 1);
  glVertex2f(0, 64);
  glEnd();
  glEnable(GL_BLEND);
  for (int e = 0; e < 5; ++e) {
    glBlendEquation(eqs[e]);
    glBlendFunc(GL_ONE, GL_ONE);
    glColor4f(0.5f, 0.4f, 0.3f, 0.5f);
    glRectf((float)e * 20 + 2, 4, (float)e * 20 + 18, 30);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glRectf((float)e * 20 + 2, 34, (float)e * 20 + 18, 60);
  }
  GLint v;
  glGetIntegerv(GL_BLEND_EQUATION, &v);
  log_int("GL_BLEND_EQUATION", v);
  glBlendEquation(GL_ONE);
  log_error("glBlendEquation(GL_ONE)");
  GLubyte px[4];
  glReadPixels(3 * 20 + 10, 16, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
  log_bytes("GL_MIN pixel", 4, px);
  return case_finish();
}
