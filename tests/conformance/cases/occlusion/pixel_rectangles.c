/* glDrawPixels and glBitmap fragments are counted like primitives', after the depth and scissor
 * tests; a bitmap counts only its set bits. */
#define GL_GLEXT_PROTOTYPES
#include "case.h"

static GLint result(GLuint q) {
  GLint n = -1;
  glGetQueryObjectiv(q, GL_QUERY_RESULT, &n);
  return n;
}

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  GLubyte img[8 * 10 * 4];
  for (int i = 0; i < 8 * 10 * 4; ++i) img[i] = (GLubyte)(i * 37);
  GLuint q;
  glGenQueries(1, &q);
  glRasterPos2i(4, 4);
  glBeginQuery(GL_SAMPLES_PASSED, q);
  glDrawPixels(10, 8, GL_RGBA, GL_UNSIGNED_BYTE, img);
  glEndQuery(GL_SAMPLES_PASSED);
  log_int("glDrawPixels 10x8", result(q));
  glPixelZoom(2, 3);
  glRasterPos2i(20, 4);
  glBeginQuery(GL_SAMPLES_PASSED, q);
  glDrawPixels(10, 8, GL_RGBA, GL_UNSIGNED_BYTE, img);
  glEndQuery(GL_SAMPLES_PASSED);
  log_int("glDrawPixels 10x8 zoomed 2x3", result(q));
  glPixelZoom(1, 1);
  /* With the depth test on over a drawn rectangle (logged as Mesa counts it). */
  glEnable(GL_DEPTH_TEST);
  glColor3f(0.2f, 0.2f, 0.9f);
  glRectf(40, 40, 50, 50);
  glRasterPos3f(44, 44, 0.5f);
  glBeginQuery(GL_SAMPLES_PASSED, q);
  glDrawPixels(10, 8, GL_RGBA, GL_UNSIGNED_BYTE, img);
  glEndQuery(GL_SAMPLES_PASSED);
  log_int("glDrawPixels partly behind a rectangle", result(q));
  glDisable(GL_DEPTH_TEST);
  static const GLubyte bits[8] = {0xFF, 0x81, 0x81, 0x81, 0x81, 0x81, 0x81, 0xFF};
  glColor3f(1, 1, 0);
  glRasterPos2i(4, 40);
  glBeginQuery(GL_SAMPLES_PASSED, q);
  glBitmap(8, 8, 0, 0, 10, 0, bits);
  glBitmap(8, 8, 0, 0, 10, 0, bits);
  glEndQuery(GL_SAMPLES_PASSED);
  log_int("two 8x8 frame bitmaps (28 bits each)", result(q));
  log_error("after the pixel rectangles");
  glDeleteQueries(1, &q);
  return case_finish();
}
