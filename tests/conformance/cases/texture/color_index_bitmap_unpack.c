/* glTexImage1D/2D/3D of GL_COLOR_INDEX / GL_BITMAP data under the unpack parameters (GL 1.5
 * §3.8.1, §3.6.4): GL_UNPACK_ALIGNMENT (rows of ceil(l / 8) bytes padded to it),
 * GL_UNPACK_SKIP_PIXELS and SKIP_ROWS, ROW_LENGTH (bits a row), LSB_FIRST, and for 3D
 * GL_UNPACK_IMAGE_HEIGHT and SKIP_IMAGES; each bit the index 0 or 1 of the I_TO_* maps. */
#include "color_index_util.h"

int main(int argc, char** argv) {
  const GLubyte* bits = ci_bitmap_start(argc, argv, 48, 16);
  /* Rows of 4 bits padded to 4 bytes. */
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  ci_image_2d(2, "2D 4x4 alignment 4", GL_RGBA, 4, 4, GL_BITMAP, bits);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  /* 4x4 from rows of 12 bits (2 bytes with alignment 2), skipping 3 pixels and 2 rows. */
  glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 12);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 3);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 2);
  ci_image_2d(0, "2D 4x4 skips", GL_RGBA, 4, 4, GL_BITMAP, bits);
  glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
  ci_image_2d(1, "2D 4x4 skips LSB first", GL_LUMINANCE_ALPHA, 4, 4, GL_BITMAP, bits);
  glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 16, 0, GL_COLOR_INDEX, GL_BITMAP, bits + 4);
  log_error("1D 16 skip 3");
  ci_log_texels("1D", GL_TEXTURE_1D, 16);
  /* 3D 4x2x2: images of 3 rows (2 bytes each, alignment 2), the first image skipped. */
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 1);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
  glPixelStorei(GL_UNPACK_IMAGE_HEIGHT, 3);
  glPixelStorei(GL_UNPACK_SKIP_IMAGES, 1);
  glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 4, 2, 2, 0, GL_COLOR_INDEX, GL_BITMAP, bits);
  log_error("3D 4x2x2");
  ci_log_texels("3D", GL_TEXTURE_3D, 16);
  return case_finish();
}
