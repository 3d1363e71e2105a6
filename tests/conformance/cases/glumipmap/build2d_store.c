/* gluBuild2DMipmaps reads the image with the unpack modes (alignment, row length, skip rows
 * and pixels, swap bytes) and restores them afterwards; levels after the first two are
 * padded to the caller's alignment (GLU 1.3 3.2). The sizes keep the first two levels'
 * rows aligned: libGLU uploads those unpadded and would read past its buffer otherwise. */
#include <GL/glu.h>

#include "mip_util.h"

static void log_unpack(void) {
  GLint v[5];
  glGetIntegerv(GL_UNPACK_ALIGNMENT, &v[0]);
  glGetIntegerv(GL_UNPACK_ROW_LENGTH, &v[1]);
  glGetIntegerv(GL_UNPACK_SKIP_ROWS, &v[2]);
  glGetIntegerv(GL_UNPACK_SKIP_PIXELS, &v[3]);
  glGetIntegerv(GL_UNPACK_SWAP_BYTES, &v[4]);
  log_ints("unpack alignment, row length, skip rows, skip pixels, swap", 5, v);
}

int main(int argc, char** argv) {
  case_init(argc, argv, 8, 8);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 11);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 2);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 3);
  mip_build_2d("RGB 8x4 in an 11-wide image", GL_RGB, 8, 4, GL_RGB, GL_UNSIGNED_BYTE, 11 * 8 * 3,
               1);
  log_unpack();
  mip_build_2d("RGB 6x3 in an 11-wide image", GL_RGB, 6, 3, GL_RGB, GL_UNSIGNED_BYTE, 11 * 8 * 3,
               2);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
  glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_TRUE);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
  mip_build_2d("swapped USHORT RGBA 4x4", GL_RGBA, 4, 4, GL_RGBA, GL_UNSIGNED_SHORT, 4 * 4 * 8, 3);
  mip_build_2d("swapped SHORT LA 3x5", GL_RGBA, 3, 5, GL_LUMINANCE_ALPHA, GL_SHORT, 3 * 5 * 4, 4);
  mip_build_2d_as("swapped 5_6_5 6x2", GL_RGBA, 6, 2, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, 6 * 2 * 2, 5,
                  1, 2);
  mip_build_2d("swapped INT RGB 4x2", GL_RGBA, 4, 2, GL_RGB, GL_INT, 4 * 2 * 12, 6);
  log_unpack();
  return case_finish();
}
