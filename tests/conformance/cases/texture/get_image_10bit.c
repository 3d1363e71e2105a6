/* glGetTexImage of an RGBA8 texture as the 10-bit packed types UNSIGNED_INT_10_10_10_2 and
 * _2_10_10_10_REV, RGBA and BGRA (GL 1.5 §6.1.4, §4.3.2 table 4.7: each field is
 * round(c * (2^b - 1)) of the stored component c = k / 255), and a 10_10_10_2 upload read back
 * both packed and as bytes. Logged as hexadecimal words. */
#include "tex_util.h"

#define N 8 /* texels: a 4 x 2 image */

int main(int argc, char** argv) {
  case_init(argc, argv, 16, 16);
  tex_readback_upload();
  static const GLenum kFormat[4] = {GL_RGBA, GL_RGBA, GL_BGRA, GL_BGRA};
  static const GLenum kType[4] = {GL_UNSIGNED_INT_10_10_10_2, GL_UNSIGNED_INT_2_10_10_10_REV,
                                  GL_UNSIGNED_INT_10_10_10_2, GL_UNSIGNED_INT_2_10_10_10_REV};
  static const char* kName[4] = {"RGBA 10_10_10_2", "RGBA 2_10_10_10_REV", "BGRA 10_10_10_2",
                                 "BGRA 2_10_10_10_REV"};
  GLuint back[N * 4];
  for (int k = 0; k < 4; ++k) {
    glGetTexImage(GL_TEXTURE_2D, 0, kFormat[k], kType[k], back);
    log_error(kName[k]);
    tex_log_hex(kName[k], N, 4, back);
  }
  const GLuint packed[N] = {0xFFC00003u, 0x00000000u, 0x12345678u, 0x9ABCDEF1u,
                            0x3FF003FEu, 0xC03FF801u, 0xFFFFFFFFu, 0x80200802u};
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 4, 2, 0, GL_RGBA, GL_UNSIGNED_INT_10_10_10_2, packed);
  log_error("upload 10_10_10_2");
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, back);
  log_bytes("10_10_10_2 upload as bytes", N * 4, (const GLubyte*)back);
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_INT_10_10_10_2, back);
  tex_log_hex("10_10_10_2 round trip", N, 4, back);
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGB, GL_UNSIGNED_INT_2_10_10_10_REV, back);
  log_error("RGB with 2_10_10_10_REV");
  return case_finish();
}
