/* Unpack parameters: GL_UNPACK_ALIGNMENT 1/2/4/8 with odd row sizes, GL_UNPACK_ROW_LENGTH,
 * GL_UNPACK_SKIP_PIXELS and GL_UNPACK_SKIP_ROWS selecting a sub-rectangle of a larger image.
 * Every draw reads its own copy of the image: Mesa 22 caches the texture of a glDrawPixels by
 * client pointer and size and reuses it when only the unpack state changed. */
#include "case.h"

static GLubyte big[8][64 * 64 * 4];

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 32);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  for (int k = 0; k < 8; ++k)
    for (int i = 0; i < 64 * 64 * 4; ++i) big[k][i] = (GLubyte)((i * 7) ^ (i >> 5));
  static const int aligns[4] = {1, 2, 4, 8};
  for (int a = 0; a < 4; ++a) {
    glPixelStorei(GL_UNPACK_ALIGNMENT, aligns[a]);
    glRasterPos2i(a * 16, 0);
    glDrawPixels(7, 9, GL_RGB, GL_UNSIGNED_BYTE, big[a]);
    glRasterPos2i(a * 16 + 8, 0);
    glDrawPixels(5, 11, GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, big[4 + a]);
  }
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 37);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 5);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 3);
  glRasterPos2i(2, 16);
  glDrawPixels(13, 14, GL_RGBA, GL_UNSIGNED_BYTE, big[0]);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 19);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 1);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 7);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
  glRasterPos2i(20, 16);
  glDrawPixels(15, 12, GL_BGR, GL_UNSIGNED_BYTE, big[1]);
  glRasterPos2i(40, 16);
  glDrawPixels(20, 15, GL_LUMINANCE, GL_UNSIGNED_SHORT, big[2]);
  log_error("glDrawPixels");
  return case_finish();
}
