/* GL_COLOR_INDEX images in an RGBA context: indices coloured by the GL_PIXEL_MAP_I_TO_R/G/B/A
 * tables, the index masked by each table's size (unsigned byte, signed short and GL_BITMAP
 * indices). Index shift and offset are in color_index_shift. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 32, 16);
  case_pixel_projection();
  glClearColor(0.2f, 0.2f, 0.2f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  GLfloat r[8], g[8], b[4], a[1] = {1.0f};
  for (int i = 0; i < 8; ++i) r[i] = i / 7.0f, g[i] = (7 - i) / 7.0f;
  for (int i = 0; i < 4; ++i) b[i] = i / 3.0f;
  glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 8, r);
  glPixelMapfv(GL_PIXEL_MAP_I_TO_G, 8, g);
  glPixelMapfv(GL_PIXEL_MAP_I_TO_B, 4, b);
  glPixelMapfv(GL_PIXEL_MAP_I_TO_A, 1, a);
  log_error("glPixelMapfv I_TO_*");
  GLubyte idx[8 * 16];
  for (int i = 0; i < 8 * 16; ++i) idx[i] = (GLubyte)i;
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glRasterPos2i(0, 0);
  glDrawPixels(8, 16, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, idx);
  GLuint uidx[8 * 16];
  for (int i = 0; i < 8 * 16; ++i) uidx[i] = (GLuint)(i * 3 + 1000);
  glRasterPos2i(8, 0);
  glDrawPixels(8, 16, GL_COLOR_INDEX, GL_UNSIGNED_INT, uidx);
  GLshort sidx[8 * 16];
  for (int i = 0; i < 8 * 16; ++i) sidx[i] = (GLshort)(i - 64);
  glRasterPos2i(16, 0);
  glDrawPixels(8, 16, GL_COLOR_INDEX, GL_SHORT, sidx);
  static const GLubyte bits[16] = {0xF0, 0x0F, 0xAA, 0x55, 0xFF, 0x00, 0x81, 0x42,
                                   0x24, 0x18, 0xC3, 0x3C, 0xE7, 0x7E, 0x99, 0x66};
  glRasterPos2i(24, 0);
  glDrawPixels(8, 16, GL_COLOR_INDEX, GL_BITMAP, bits);
  log_error("glDrawPixels GL_COLOR_INDEX");
  return case_finish();
}
