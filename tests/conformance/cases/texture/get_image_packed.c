/* glGetTexImage of one RGBA8 texture in every GL 1.5 type but the 10-bit packed ones
 * (texture/get_image_10bit) (GL 1.5 §6.1.4, §4.3.2 table 4.7): the 32-bit types must give each
 * stored byte replicated (c * (2^32 - 1) for c = b / 255), and every packed type of table 3.8
 * its fields rounded from the stored components. The same bytes drawn with glDrawPixels and
 * read with glReadPixels as UNSIGNED_INT and INT must agree. Each readback is logged as
 * hexadecimal elements so that no wide integer is compared with a tolerance. */
#include "tex_util.h"

#define N 8 /* texels: a 4 x 2 image */

struct readback {
  GLenum format, type;
  const char* name;
  int elements, bytes; /* per texel */
};

int main(int argc, char** argv) {
  case_init(argc, argv, 16, 16);
  tex_readback_upload();
  static const struct readback kReads[] = {
      {GL_RGBA, GL_UNSIGNED_BYTE, "RGBA UNSIGNED_BYTE", 4, 1},
      {GL_RGBA, GL_BYTE, "RGBA BYTE", 4, 1},
      {GL_RGBA, GL_UNSIGNED_SHORT, "RGBA UNSIGNED_SHORT", 4, 2},
      {GL_RGBA, GL_SHORT, "RGBA SHORT", 4, 2},
      {GL_RGBA, GL_UNSIGNED_INT, "RGBA UNSIGNED_INT", 4, 4},
      {GL_RGBA, GL_INT, "RGBA INT", 4, 4},
      {GL_BGRA, GL_UNSIGNED_INT, "BGRA UNSIGNED_INT", 4, 4},
      {GL_RED, GL_UNSIGNED_INT, "RED UNSIGNED_INT", 1, 4},
      {GL_ALPHA, GL_INT, "ALPHA INT", 1, 4},
      {GL_RGB, GL_UNSIGNED_BYTE_3_3_2, "RGB 3_3_2", 1, 1},
      {GL_RGB, GL_UNSIGNED_BYTE_2_3_3_REV, "RGB 2_3_3_REV", 1, 1},
      {GL_RGB, GL_UNSIGNED_SHORT_5_6_5, "RGB 5_6_5", 1, 2},
      {GL_RGB, GL_UNSIGNED_SHORT_5_6_5_REV, "RGB 5_6_5_REV", 1, 2},
      {GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4, "RGBA 4_4_4_4", 1, 2},
      {GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4_REV, "RGBA 4_4_4_4_REV", 1, 2},
      {GL_BGRA, GL_UNSIGNED_SHORT_4_4_4_4, "BGRA 4_4_4_4", 1, 2},
      {GL_RGBA, GL_UNSIGNED_SHORT_5_5_5_1, "RGBA 5_5_5_1", 1, 2},
      {GL_RGBA, GL_UNSIGNED_SHORT_1_5_5_5_REV, "RGBA 1_5_5_5_REV", 1, 2},
      {GL_BGRA, GL_UNSIGNED_SHORT_1_5_5_5_REV, "BGRA 1_5_5_5_REV", 1, 2},
      {GL_RGBA, GL_UNSIGNED_INT_8_8_8_8, "RGBA 8_8_8_8", 1, 4},
      {GL_RGBA, GL_UNSIGNED_INT_8_8_8_8_REV, "RGBA 8_8_8_8_REV", 1, 4},
      {GL_BGRA, GL_UNSIGNED_INT_8_8_8_8, "BGRA 8_8_8_8", 1, 4},
  };
  for (size_t k = 0; k < sizeof kReads / sizeof kReads[0]; ++k) {
    const struct readback* r = &kReads[k];
    GLubyte out[N * 4 * 4];
    memset(out, 0xCD, sizeof out);
    glGetTexImage(GL_TEXTURE_2D, 0, r->format, r->type, out);
    log_error(r->name);
    tex_log_hex(r->name, N * r->elements, r->bytes, out);
  }
  /* The framebuffer path: the bytes drawn 1:1 at the origin and read back. */
  case_pixel_projection();
  glRasterPos2i(0, 0);
  GLubyte texels[N * 4];
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  glDrawPixels(4, 2, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  log_error("glDrawPixels");
  GLuint back[N * 4];
  glReadPixels(0, 0, 4, 2, GL_RGBA, GL_UNSIGNED_INT, back);
  tex_log_hex("glReadPixels RGBA UNSIGNED_INT", N * 4, 4, back);
  glReadPixels(0, 0, 4, 2, GL_RGBA, GL_INT, back);
  tex_log_hex("glReadPixels RGBA INT", N * 4, 4, back);
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, back);
  log_error("RGBA with 5_6_5");
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGB, GL_UNSIGNED_INT_8_8_8_8, back);
  log_error("RGB with 8_8_8_8");
  return case_finish();
}
