/* The packed 32-bit types (GL 1.5 3.6.4): UNSIGNED_INT_8_8_8_8(_REV) as RGBA and BGRA,
 * _10_10_10_2 and _2_10_10_10_REV as RGBA; the same source bytes each time, drawn and read
 * back. */
#include "tex_util.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 32);
  tex_stage();
  GLubyte src[4 * 4 * 4];
  for (int k = 0; k < (int)sizeof src; ++k) src[k] = (GLubyte)(k * 67 + 19);
  const GLenum fmt[6] = {GL_RGBA, GL_RGBA, GL_BGRA, GL_BGRA, GL_RGBA, GL_RGBA};
  const GLenum type[6] = {GL_UNSIGNED_INT_8_8_8_8,    GL_UNSIGNED_INT_8_8_8_8_REV,
                          GL_UNSIGNED_INT_8_8_8_8,    GL_UNSIGNED_INT_8_8_8_8_REV,
                          GL_UNSIGNED_INT_10_10_10_2, GL_UNSIGNED_INT_2_10_10_10_REV};
  glEnable(GL_TEXTURE_2D);
  for (int k = 0; k < 6; ++k) tex_upload_cell(k, fmt[k], type[k], src);
  return case_finish();
}
