/* glTexImage1D/2D/3D of GL_COLOR_INDEX / GL_BITMAP data (GL 1.5 §3.8.1, §3.6.4): each bit is the
 * index 0 or 1, coloured by entries 0 and 1 of the I_TO_* maps, and GL_UNPACK_LSB_FIRST. The other
 * unpack parameters (alignment, skips, row length, 3D image height) are in
 * color_index_bitmap_unpack. */
#include "color_index_util.h"

int main(int argc, char** argv) {
  const GLubyte* bits = ci_bitmap_start(argc, argv, 64, 32);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  ci_image_2d(0, "2D 8x8 MSB first", GL_RGBA, 8, 8, GL_BITMAP, bits);
  glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
  ci_image_2d(1, "2D 8x8 LSB first", GL_RGBA, 8, 8, GL_BITMAP, bits);
  glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
  ci_image_2d(2, "2D 8x4 LUMINANCE_ALPHA LSB first", GL_LUMINANCE_ALPHA, 8, 4, GL_BITMAP, bits);
  glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
  glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 16, 0, GL_COLOR_INDEX, GL_BITMAP, bits + 4);
  log_error("1D 16");
  ci_log_texels("1D", GL_TEXTURE_1D, 16);
  glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 8, 2, 2, 0, GL_COLOR_INDEX, GL_BITMAP, bits + 8);
  log_error("3D 8x2x2");
  ci_log_texels("3D", GL_TEXTURE_3D, 32);
  return case_finish();
}
