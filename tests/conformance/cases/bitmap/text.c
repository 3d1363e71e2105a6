/* glBitmap as a bitmap font: 8 x 8 glyphs drawn in a row with xmove advances (integer and
 * fractional), a newline by ymove, the origin offsets (xorig, yorig) and colour changes latched
 * by glRasterPos only. */
#include "case.h"

static const GLubyte glyphs[4][8] = {
    {0x18, 0x24, 0x42, 0x7E, 0x42, 0x42, 0x42, 0x00}, /* A, bottom row first: upside down */
    {0x7C, 0x42, 0x42, 0x7C, 0x42, 0x42, 0x7C, 0x00},
    {0x3C, 0x42, 0x40, 0x40, 0x40, 0x42, 0x3C, 0x00},
    {0xFF, 0x81, 0xBD, 0xA5, 0xA5, 0xBD, 0x81, 0xFF}};

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 32);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glColor3f(1, 1, 1);
  glRasterPos2i(1, 22);
  for (int i = 0; i < 6; ++i) glBitmap(8, 8, 0, 0, 9, 0, glyphs[i % 4]);
  glColor3f(1, 0, 0); /* no effect until the next glRasterPos */
  glBitmap(8, 8, 0, 0, 0, 0, glyphs[3]);
  glRasterPos2f(1.6f, 12.4f);
  for (int i = 0; i < 6; ++i) glBitmap(8, 8, 0, 0, 9.5f, 0.25f, glyphs[i % 4]);
  glColor3f(0, 1, 0);
  glRasterPos2i(10, 10);
  glBitmap(8, 8, 4.0f, 8.0f, 0, -8, glyphs[2]);  /* origin offset: drawn at (6, 2) */
  glBitmap(8, 8, -20.0f, 0.0f, 0, 0, glyphs[1]); /* drawn at (30, 2) */
  GLfloat p[4];
  glGetFloatv(GL_CURRENT_RASTER_POSITION, p);
  log_floats("raster position after the moves", 4, p);
  log_error("glBitmap");
  return case_finish();
}
