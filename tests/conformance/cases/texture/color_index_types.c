/* glTexImage2D of GL_COLOR_INDEX data of every index type (GL 1.5 §3.8.1): each index becomes
 * RGBA through the I_TO_R/G/B/A maps (index masked by each map's size), then the internal format
 * (RGBA, RGB, LUMINANCE, ALPHA, INTENSITY, LUMINANCE_ALPHA) keeps its components. Signed and float
 * indices, and indices larger than the maps. */
#include "color_index_util.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 48);
  tex_stage();
  ci_maps(16, 8, 32, 4);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  GLubyte ub[16];
  GLbyte sb[16];
  GLushort us[16];
  GLshort ss[16];
  GLuint ui[16];
  GLint si[16];
  GLfloat fl[16];
  for (int i = 0; i < 16; ++i) {
    ub[i] = (GLubyte)(i * 17 + 3);
    sb[i] = (GLbyte)(i * 9 - 70);
    us[i] = (GLushort)(i * 4099 + 5);
    ss[i] = (GLshort)(i * 301 - 2000);
    ui[i] = (GLuint)i * 0x10001001u + 7u;
    si[i] = i * 77 - 600;
    fl[i] = (GLfloat)i * 2.75f - 3.5f;
  }
  static const GLenum kType[7] = {GL_UNSIGNED_BYTE, GL_BYTE, GL_UNSIGNED_SHORT, GL_SHORT,
                                  GL_UNSIGNED_INT,  GL_INT,  GL_FLOAT};
  static const char* kName[7] = {"UNSIGNED_BYTE", "BYTE", "UNSIGNED_SHORT", "SHORT",
                                 "UNSIGNED_INT",  "INT",  "FLOAT"};
  const void* data[7] = {ub, sb, us, ss, ui, si, fl};
  for (int k = 0; k < 7; ++k) ci_image_2d(k, kName[k], GL_RGBA, 4, 4, kType[k], data[k]);
  static const GLenum kInternal[5] = {GL_RGB, GL_LUMINANCE, GL_ALPHA, GL_INTENSITY,
                                      GL_LUMINANCE_ALPHA};
  for (int k = 0; k < 5; ++k) {
    char name[40];
    snprintf(name, sizeof name, "internal 0x%04x", (unsigned)kInternal[k]);
    ci_image_2d(7 + k, name, kInternal[k], 4, 4, GL_UNSIGNED_BYTE, ub);
  }
  return case_finish();
}
