/* GL_UNPACK_ALIGNMENT 1, 2, 4 and 8 on 1x4 and 2x4 RGB images (rows of 3 and 6 bytes) from
 * the same byte pattern: each row starts at the next multiple of the alignment (GL 1.5
 * 3.6.4). Drawn in eight cells, and read back with glGetTexImage. */
#include "tex_util.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 96, 48);
  tex_stage();
  GLubyte src[256];
  for (int k = 0; k < 256; ++k) src[k] = (GLubyte)(k * 37 + 11);
  glEnable(GL_TEXTURE_2D);
  const GLint align[4] = {1, 2, 4, 8};
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  for (int w = 1; w <= 2; ++w)
    for (int k = 0; k < 4; ++k) {
      glPixelStorei(GL_UNPACK_ALIGNMENT, align[k]);
      glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, w, 4, 0, GL_RGB, GL_UNSIGNED_BYTE, src);
      log_error("upload");
      tex_params(GL_NEAREST, GL_NEAREST, GL_REPEAT);
      const float y = 24.0f * (float)(w - 1);
      tex_quad(24.0f * (float)k, y, 24.0f * (float)(k + 1), y + 24, 0, 0, 1, 1);
      GLubyte back[24];
      glGetTexImage(GL_TEXTURE_2D, 0, GL_RGB, GL_UNSIGNED_BYTE, back);
      log_bytes("texels", 12 * w, back);
    }
  GLint v;
  glGetIntegerv(GL_UNPACK_ALIGNMENT, &v);
  log_int("GL_UNPACK_ALIGNMENT", v);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 3);
  log_error("alignment 3");
  return case_finish();
}
