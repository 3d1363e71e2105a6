/* GL_UNPACK_SWAP_BYTES with GL_UNSIGNED_SHORT, GL_UNSIGNED_SHORT_5_6_5, GL_UNSIGNED_INT_8_8_8_8 and
 * GL_FLOAT data stored in the opposite byte order; GL_UNSIGNED_BYTE is unaffected. */
#include "case.h"

#include <GL/glext.h>
#include <string.h>

static void swap(void* p, int size, int count) {
  GLubyte* b = (GLubyte*)p;
  for (int i = 0; i < count; ++i, b += size)
    for (int k = 0; k < size / 2; ++k) {
      const GLubyte t = b[k];
      b[k] = b[size - 1 - k];
      b[size - 1 - k] = t;
    }
}

int main(int argc, char** argv) {
  case_init(argc, argv, 40, 8);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_TRUE);
  static GLushort us[64 * 3];
  static GLushort p565[64];
  static GLuint p8888[64];
  static GLfloat f[64 * 4];
  static GLubyte ub[64 * 3];
  for (int i = 0; i < 64; ++i) {
    const int x = i % 8, y = i / 8;
    us[3 * i] = (GLushort)(x * 9000), us[3 * i + 1] = (GLushort)(y * 9000), us[3 * i + 2] = 0x1234;
    p565[i] = (GLushort)((x * 4) << 11 | (y * 9) << 5 | 0x0F);
    p8888[i] = (GLuint)(x * 32) << 24 | (GLuint)(y * 32) << 16 | 0x8000u | 0xFFu;
    f[4 * i] = x / 7.0f, f[4 * i + 1] = y / 7.0f, f[4 * i + 2] = 0.5f, f[4 * i + 3] = 1.0f;
    ub[3 * i] = (GLubyte)(x * 30), ub[3 * i + 1] = (GLubyte)(y * 30), ub[3 * i + 2] = 77;
  }
  swap(us, 2, 64 * 3);
  swap(p565, 2, 64);
  swap(p8888, 4, 64);
  swap(f, 4, 64 * 4);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glRasterPos2i(0, 0);
  glDrawPixels(8, 8, GL_RGB, GL_UNSIGNED_SHORT, us);
  glRasterPos2i(8, 0);
  glDrawPixels(8, 8, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, p565);
  glRasterPos2i(16, 0);
  glDrawPixels(8, 8, GL_RGBA, GL_UNSIGNED_INT_8_8_8_8, p8888);
  glRasterPos2i(24, 0);
  glDrawPixels(8, 8, GL_RGBA, GL_FLOAT, f);
  glRasterPos2i(32, 0);
  glDrawPixels(8, 8, GL_RGB, GL_UNSIGNED_BYTE, ub);
  log_error("glDrawPixels swapped");
  GLint v;
  glGetIntegerv(GL_UNPACK_SWAP_BYTES, &v);
  log_int("GL_UNPACK_SWAP_BYTES", v);
  return case_finish();
}
