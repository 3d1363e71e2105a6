/* GL_UNPACK_SWAP_BYTES on 16- and 32-bit components and on a packed type (GL 1.5 3.6.4): the
 * same bytes uploaded as RGBA UNSIGNED_SHORT, UNSIGNED_INT and UNSIGNED_SHORT_4_4_4_4,
 * unswapped (cells 0-2) and swapped (cells 3-5). */
#include "tex_util.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 32);
  tex_stage();
  GLubyte src[4 * 4 * 4 * 4];
  for (int k = 0; k < (int)sizeof src; ++k) src[k] = (GLubyte)(k * 53 + 7);
  const GLenum type[3] = {GL_UNSIGNED_SHORT, GL_UNSIGNED_INT, GL_UNSIGNED_SHORT_4_4_4_4};
  glEnable(GL_TEXTURE_2D);
  for (int swap = 0; swap < 2; ++swap) {
    glPixelStorei(GL_UNPACK_SWAP_BYTES, swap);
    for (int k = 0; k < 3; ++k) tex_upload_cell(3 * swap + k, GL_RGBA, type[k], src);
  }
  GLint v;
  glGetIntegerv(GL_UNPACK_SWAP_BYTES, &v);
  log_int("GL_UNPACK_SWAP_BYTES", v);
  return case_finish();
}
