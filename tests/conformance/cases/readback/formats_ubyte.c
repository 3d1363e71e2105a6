/* glReadPixels with GL_UNSIGNED_BYTE in RGBA, RGB, BGRA, LUMINANCE, ALPHA, RED, GREEN, BLUE. */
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
  static const GLenum fmts[8] = {GL_RGBA,  GL_RGB, GL_BGRA,  GL_LUMINANCE,
                                 GL_ALPHA, GL_RED, GL_GREEN, GL_BLUE};
  static const int n[8] = {4, 3, 4, 1, 1, 1, 1, 1};
  static const char* names[8] = {"GL_RGBA",  "GL_RGB", "GL_BGRA",  "GL_LUMINANCE",
                                 "GL_ALPHA", "GL_RED", "GL_GREEN", "GL_BLUE"};
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  for (int i = 0; i < 8; ++i) {
    GLubyte px[8];
    glReadPixels(7, 4, 2, 1, fmts[i], GL_UNSIGNED_BYTE, px);
    log_bytes(names[i], 2 * n[i], px);
  }
  GLubyte lum[2];
  glReadPixels(3, 12, 2, 1, GL_LUMINANCE, GL_UNSIGNED_BYTE, lum);
  log_bytes("GL_LUMINANCE of white (clamped sum)", 2, lum);
  return case_finish();
}
