/* gluScaleImage between component types: each GL type in and out (the 16-bit working form
 * widens and narrows them as libGLU does), packed pixel types, and GL_BITMAP colour indices. */
#include <GL/glu.h>
#include <stdio.h>
#include <string.h>
#include "case.h"

static const GLenum kTypes[] = {GL_UNSIGNED_BYTE, GL_BYTE,         GL_UNSIGNED_SHORT, GL_SHORT,
                                GL_UNSIGNED_INT,  GL_INT,          GL_FLOAT};
static const char* kNames[] = {"ubyte", "byte", "ushort", "short", "uint", "int", "float"};
static const int kSizes[] = {1, 1, 2, 2, 4, 4, 4};

int main(int argc, char** argv) {
  case_init(argc, argv, 16, 16);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  GLubyte in[3 * 2 * 2 * 4];
  GLubyte out[5 * 3 * 2 * 4];
  GLfloat fin[3 * 2 * 2];
  for (int i = 0; i < 12; ++i) fin[i] = (GLfloat)((i * 5) % 12) / 11.0f;
  for (int t = 0; t < 7; ++t) {
    /* the same pattern in each input type: bytes for the integer types, [0,1] for float */
    for (int i = 0; i < (int)sizeof in; ++i) in[i] = (GLubyte)((i * 53 + 7) % 251);
    if (kTypes[t] == GL_FLOAT) memcpy(in, fin, sizeof fin);
    for (int u = 0; u < 7; ++u) {
      char name[64];
      memset(out, 0, sizeof out);
      GLint rc = gluScaleImage(GL_LUMINANCE_ALPHA, 3, 2, kTypes[t], in, 5, 3, kTypes[u], out);
      snprintf(name, sizeof name, "%s -> %s", kNames[t], kNames[u]);
      log_int(name, rc);
      log_bytes(name, 5 * 3 * 2 * kSizes[u], out);
    }
  }
  GLushort p565[6] = {0xF800, 0x07E0, 0x001F, 0xFFFF, 0x1234, 0x8888};
  GLubyte p332[6];
  log_int("565 -> 332", gluScaleImage(GL_RGB, 3, 2, GL_UNSIGNED_SHORT_5_6_5, p565, 3, 2,
                                      GL_UNSIGNED_BYTE_3_3_2, p332));
  log_bytes("565 -> 332", 6, p332);
  GLuint p8888[4] = {0x11223344u, 0xFF00FF00u, 0x80808080u, 0x0000FFFFu};
  GLushort p4444[9];
  log_int("8888 -> 4444 3x3", gluScaleImage(GL_RGBA, 2, 2, GL_UNSIGNED_INT_8_8_8_8, p8888, 3, 3,
                                            GL_UNSIGNED_SHORT_4_4_4_4_REV, p4444));
  log_bytes("8888 -> 4444 3x3", 18, (const GLubyte*)p4444);
  GLuint p1010[4] = {0xFFFFFFFFu, 0x40000000u, 0x3FF003FFu, 0x12345678u};
  GLushort p5551[1];
  log_int("2101010 -> 5551", gluScaleImage(GL_BGRA, 2, 2, GL_UNSIGNED_INT_2_10_10_10_REV, p1010,
                                           1, 1, GL_UNSIGNED_SHORT_5_5_5_1, p5551));
  log_bytes("2101010 -> 5551", 2, (const GLubyte*)p5551);
  GLubyte bits[2] = {0xA5, 0x3C};
  GLubyte idx[4 * 4];
  log_int("bitmap -> index", gluScaleImage(GL_COLOR_INDEX, 8, 2, GL_BITMAP, bits, 4, 4,
                                           GL_UNSIGNED_BYTE, idx));
  log_bytes("bitmap -> index", 16, idx);
  glClear(GL_COLOR_BUFFER_BIT);
  return case_finish();
}
