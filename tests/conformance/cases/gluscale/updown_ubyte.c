/* gluScaleImage on GL_UNSIGNED_BYTE RGBA: enlarging, shrinking by a non-integer factor, an exact
 * halving (libGLU's 2x2 rounding average) and a 1-pixel-wide image; the output bytes are logged. */
#include <GL/glu.h>
#include "case.h"

static GLubyte src[4 * 5 * 4];
static GLubyte dst[4 * 9 * 7];

static void scale(const char* name, GLenum format, int wi, int hi, int wo, int ho) {
  GLint rc = gluScaleImage(format, wi, hi, GL_UNSIGNED_BYTE, src, wo, ho, GL_UNSIGNED_BYTE, dst);
  log_int(name, rc);
  log_bytes(name, wo * ho * (format == GL_RGBA ? 4 : format == GL_RGB ? 3 : 1), dst);
}

int main(int argc, char** argv) {
  case_init(argc, argv, 16, 16);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  for (int i = 0; i < (int)sizeof src; ++i) src[i] = (GLubyte)((i * 37 + 11) % 256);
  scale("rgba 4x4 -> 2x2", GL_RGBA, 4, 4, 2, 2);
  scale("rgba 5x4 -> 3x2", GL_RGBA, 5, 4, 3, 2);
  scale("rgba 3x2 -> 7x5", GL_RGBA, 3, 2, 7, 5);
  scale("rgb 5x3 -> 9x7", GL_RGB, 5, 3, 9, 7);
  scale("luminance 1x5 -> 1x2", GL_LUMINANCE, 1, 5, 1, 2);
  scale("alpha 6x1 -> 4x1", GL_ALPHA, 6, 1, 4, 1);
  scale("rgba 4x4 -> 4x4", GL_RGBA, 4, 4, 4, 4);
  glClear(GL_COLOR_BUFFER_BIT);
  return case_finish();
}
