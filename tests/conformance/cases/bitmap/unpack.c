/* glBitmap under the unpack state: GL_UNPACK_LSB_FIRST, GL_UNPACK_ALIGNMENT with odd widths,
 * GL_UNPACK_ROW_LENGTH and GL_UNPACK_SKIP_PIXELS/ROWS (bit offsets within bytes); swap bytes has
 * no effect on bitmaps. */
#include "case.h"

static GLubyte data[32 * 8];

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 32);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  for (int i = 0; i < (int)sizeof data; ++i) data[i] = (GLubyte)(i * 37 + 11);
  glColor3f(1, 1, 1);
  glRasterPos2i(0, 0);
  glBitmap(13, 10, 0, 0, 16, 0, data); /* alignment 4 */
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glBitmap(13, 10, 0, 0, 16, 0, data);
  glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
  glBitmap(13, 10, 0, 0, 16, 0, data);
  glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
  glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_TRUE);
  glBitmap(13, 10, 0, 0, 0, 0, data);
  glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_FALSE);
  glRasterPos2i(0, 16);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 40);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 3);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 2);
  glBitmap(20, 12, 0, 0, 24, 0, data);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 13);
  glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
  glBitmap(20, 12, 0, 0, 24, 0, data);
  log_error("glBitmap with unpack state");
  return case_finish();
}
