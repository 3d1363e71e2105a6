/* glBitmap with an invalid raster position draws nothing and does not move the position; a
 * NULL/empty bitmap just moves a valid one (the usual way to move off-screen); bitmaps partly
 * outside the window are clipped. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 32, 32);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  static GLubyte ones[16 * 16 / 8];
  for (int i = 0; i < (int)sizeof ones; ++i) ones[i] = 0xFF;
  glColor3f(1, 1, 1);
  glRasterPos2i(40, 4);
  GLint valid;
  glGetIntegerv(GL_CURRENT_RASTER_POSITION_VALID, &valid);
  log_int("valid after glRasterPos outside", valid);
  glBitmap(16, 16, 0, 0, -30, 0, ones);
  GLfloat p[4];
  glGetFloatv(GL_CURRENT_RASTER_POSITION, p);
  log_floats("position after glBitmap (invalid)", 4, p);
  glRasterPos2i(2, 2);
  glBitmap(0, 0, 0, 0, -10, -10, NULL); /* moves to (-8, -8): still valid */
  glGetIntegerv(GL_CURRENT_RASTER_POSITION_VALID, &valid);
  log_int("valid after an empty glBitmap move", valid);
  glColor3f(0, 1, 0);
  glBitmap(16, 16, 0, 0, 30, 30, ones); /* drawn at (-8, -8): clipped to the corner */
  glGetFloatv(GL_CURRENT_RASTER_POSITION, p);
  log_floats("position after the moves", 4, p);
  glBitmap(16, 16, 0, 0, 0, 0, ones); /* at (22, 22): clipped at the top right */
  log_error("glBitmap");
  return case_finish();
}
