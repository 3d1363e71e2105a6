/* glDrawPixels with the twelve GL 1.2 packed types (3-component ones with GL_RGB, 4-component
 * ones with GL_RGBA and GL_BGRA), one 8 x 8 tile each. */
#include "case.h"

#include <GL/glext.h>

static unsigned pack(const int* bits, int n, int rev, const int* v) {
  unsigned w = 0;
  int shift = 0, total = 0;
  for (int c = 0; c < n; ++c) total += bits[c];
  for (int c = 0; c < n; ++c) {
    const unsigned max = (1u << bits[c]) - 1u;
    const unsigned value = (unsigned)v[c] * max / 255u;
    if (rev) {
      w |= value << shift;
      shift += bits[c];
    } else {
      total -= bits[c];
      w |= value << total;
    }
  }
  return w;
}

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 32);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  static const GLenum types[12] = {
      GL_UNSIGNED_BYTE_3_3_2,      GL_UNSIGNED_BYTE_2_3_3_REV,    GL_UNSIGNED_SHORT_5_6_5,
      GL_UNSIGNED_SHORT_5_6_5_REV, GL_UNSIGNED_SHORT_4_4_4_4,     GL_UNSIGNED_SHORT_4_4_4_4_REV,
      GL_UNSIGNED_SHORT_5_5_5_1,   GL_UNSIGNED_SHORT_1_5_5_5_REV, GL_UNSIGNED_INT_8_8_8_8,
      GL_UNSIGNED_INT_8_8_8_8_REV, GL_UNSIGNED_INT_10_10_10_2,    GL_UNSIGNED_INT_2_10_10_10_REV};
  static const int bits[12][4] = {{3, 3, 2},    {3, 3, 2},    {5, 6, 5},       {5, 6, 5},
                                  {4, 4, 4, 4}, {4, 4, 4, 4}, {5, 5, 5, 1},    {5, 5, 5, 1},
                                  {8, 8, 8, 8}, {8, 8, 8, 8}, {10, 10, 10, 2}, {10, 10, 10, 2}};
  static const int bytes[12] = {1, 1, 2, 2, 2, 2, 2, 2, 4, 4, 4, 4};
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  for (int t = 0; t < 12; ++t) {
    const int n = t < 4 ? 3 : 4;
    const int rev = t % 2;
    const GLenum format = n == 3 ? GL_RGB : (t % 4 == 1 ? GL_BGRA : GL_RGBA);
    static GLuint store[64];
    GLubyte* data = (GLubyte*)store;
    for (int i = 0; i < 64; ++i) {
      const int v[4] = {(i % 8) * 36, (i / 8) * 36, 255 - (i % 8) * 36, 255 - (i / 8) * 20};
      const unsigned w = pack(bits[t], n, rev, v);
      if (bytes[t] == 1) data[i] = (GLubyte)w;
      if (bytes[t] == 2) ((GLushort*)data)[i] = (GLushort)w;
      if (bytes[t] == 4) ((GLuint*)data)[i] = w;
    }
    glRasterPos2i((t % 8) * 8, (t / 8) * 16);
    glDrawPixels(8, 8, format, types[t], data);
    log_error("glDrawPixels packed");
  }
  glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE_3_3_2, &bits);
  log_error("3_3_2 with GL_RGBA");
  glDrawPixels(1, 1, GL_RGB, GL_UNSIGNED_SHORT_4_4_4_4, &bits);
  log_error("4_4_4_4 with GL_RGB");
  glDrawPixels(1, 1, GL_LUMINANCE, GL_UNSIGNED_SHORT_5_6_5, &bits);
  log_error("5_6_5 with GL_LUMINANCE");
  return case_finish();
}
