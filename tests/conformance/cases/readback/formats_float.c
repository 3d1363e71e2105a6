/* glReadPixels with GL_FLOAT in RGBA, RGB, BGRA, LUMINANCE and ALPHA. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 16, 16);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  glColor4f(1, 0.5f, 0.25f, 0.75f);
  glRectf(0, 0, 8, 8);
  glColor4f(0, 0.25f, 1, 0.5f);
  glRectf(8, 0, 16, 8);
  glColor4f(1, 1, 1, 1);
  glRectf(0, 8, 16, 16);
  static const GLenum fmts[5] = {GL_RGBA, GL_RGB, GL_BGRA, GL_LUMINANCE, GL_ALPHA};
  static const int n[5] = {4, 3, 4, 1, 1};
  static const char* names[5] = {"GL_RGBA", "GL_RGB", "GL_BGRA", "GL_LUMINANCE", "GL_ALPHA"};
  for (int i = 0; i < 5; ++i) {
    GLfloat px[8];
    glReadPixels(7, 4, 2, 1, fmts[i], GL_FLOAT, px);
    log_floats(names[i], 2 * n[i], px);
  }
  return case_finish();
}
