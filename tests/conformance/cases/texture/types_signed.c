/* Signed component types on upload: BYTE, SHORT and INT sources of RGBA. GL 1.5 table 2.9
 * maps a signed c of b bits to (2c + 1) / (2^b - 1), so -128 is -1 and 127 is 1, and the
 * negative values clamp to 0 in the store (GL 1.5 3.6.4, 3.8.1). Drawn and read back. */
#include "tex_util.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 48, 16);
  tex_stage();
  GLubyte src[4 * 4 * 4 * 4];
  for (int k = 0; k < (int)sizeof src; ++k) src[k] = (GLubyte)(k * 67 + 19);
  const GLenum type[3] = {GL_BYTE, GL_SHORT, GL_INT};
  glEnable(GL_TEXTURE_2D);
  for (int k = 0; k < 3; ++k) tex_upload_cell(k, GL_RGBA, type[k], src);
  return case_finish();
}
