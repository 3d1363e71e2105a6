/* glDrawPixels of GL_RGB images in every component type: GL_BYTE, GL_UNSIGNED_SHORT, GL_SHORT,
 * GL_UNSIGNED_INT, GL_INT, GL_FLOAT (signed types map -1..1, negative values clamp to 0). */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 48, 16);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  static GLbyte b[8 * 16 * 3];
  static GLushort us[8 * 16 * 3];
  static GLshort s[8 * 16 * 3];
  static GLuint ui[8 * 16 * 3];
  static GLint si[8 * 16 * 3];
  static GLfloat f[8 * 16 * 3];
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 8; ++x) {
      const int i = (y * 8 + x) * 3;
      const double r = x / 7.0, g = y / 15.0, bl = 1.0 - r;
      b[i] = (GLbyte)(r * 127), b[i + 1] = (GLbyte)(g * 127), b[i + 2] = (GLbyte)(bl * 255 - 128);
      us[i] = (GLushort)(r * 65535), us[i + 1] = (GLushort)(g * 65535),
      us[i + 2] = (GLushort)(bl * 65535);
      s[i] = (GLshort)(r * 32767), s[i + 1] = (GLshort)(g * 32767),
      s[i + 2] = (GLshort)(bl * 32767);
      ui[i] = (GLuint)(r * 4294967295.0), ui[i + 1] = (GLuint)(g * 4294967295.0),
      ui[i + 2] = (GLuint)(bl * 4294967295.0);
      si[i] = (GLint)(r * 2147483647.0), si[i + 1] = (GLint)(g * 2147483647.0),
      si[i + 2] = (GLint)(bl * 2147483647.0);
      f[i] = (GLfloat)r, f[i + 1] = (GLfloat)g, f[i + 2] = (GLfloat)(bl * 2 - 0.5);
    }
  glRasterPos2i(0, 0);
  glDrawPixels(8, 16, GL_RGB, GL_BYTE, b);
  glRasterPos2i(8, 0);
  glDrawPixels(8, 16, GL_RGB, GL_UNSIGNED_SHORT, us);
  glRasterPos2i(16, 0);
  glDrawPixels(8, 16, GL_RGB, GL_SHORT, s);
  glRasterPos2i(24, 0);
  glDrawPixels(8, 16, GL_RGB, GL_UNSIGNED_INT, ui);
  glRasterPos2i(32, 0);
  glDrawPixels(8, 16, GL_RGB, GL_INT, si);
  glRasterPos2i(40, 0);
  glDrawPixels(8, 16, GL_RGB, GL_FLOAT, f);
  log_error("glDrawPixels");
  GLubyte px[4];
  for (int i = 0; i < 6; ++i) {
    glReadPixels(i * 8 + 5, 9, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    log_bytes("pixel", 4, px);
  }
  return case_finish();
}
