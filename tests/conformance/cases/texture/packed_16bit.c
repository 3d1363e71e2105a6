/* The packed 16-bit types of GL 1.2 (GL 1.5 3.6.4, table 3.8): UNSIGNED_SHORT_5_6_5(_REV) as
 * RGB, _4_4_4_4(_REV) and _5_5_5_1 / _1_5_5_5_REV as RGBA, and BGRA with 4_4_4_4_REV; the same
 * source bytes each time, drawn in cells and read back. */
#include "tex_util.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 32);
  tex_stage();
  GLubyte src[4 * 4 * 2];
  for (int k = 0; k < (int)sizeof src; ++k) src[k] = (GLubyte)(k * 67 + 19);
  const GLenum fmt[7] = {GL_RGB, GL_RGB, GL_RGBA, GL_RGBA, GL_RGBA, GL_RGBA, GL_BGRA};
  const GLenum type[7] = {GL_UNSIGNED_SHORT_5_6_5,      GL_UNSIGNED_SHORT_5_6_5_REV,
                          GL_UNSIGNED_SHORT_4_4_4_4,    GL_UNSIGNED_SHORT_4_4_4_4_REV,
                          GL_UNSIGNED_SHORT_5_5_5_1,    GL_UNSIGNED_SHORT_1_5_5_5_REV,
                          GL_UNSIGNED_SHORT_4_4_4_4_REV};
  glEnable(GL_TEXTURE_2D);
  for (int k = 0; k < 7; ++k) tex_upload_cell(k, fmt[k], type[k], src);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, src);
  log_error("5_6_5 with RGBA");
  return case_finish();
}
