/* A lit raster position takes the lit front colour (ambient, diffuse, specular, emission; colour
 * material) and draws bitmaps and images in it; GL_CURRENT_RASTER_COLOR is queried. */
#include "case.h"

static void mark(int i) {
  static GLubyte square[8 * 8];
  for (int k = 0; k < 64; ++k) square[k] = 0xFF;
  glBitmap(8, 8, 0, 0, 0, 0, square);
  GLfloat c[4];
  glGetFloatv(GL_CURRENT_RASTER_COLOR, c);
  log_floats(i == 0 ? "unlit" : "lit", 4, c);
}

int main(int argc, char** argv) {
  case_init(argc, argv, 48, 16);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glColor3f(0.5f, 0.25f, 0.75f);
  glRasterPos2i(0, 0);
  mark(0);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  const GLfloat pos[4] = {0, 0, 1, 0};
  glLightfv(GL_LIGHT0, GL_POSITION, pos);
  glNormal3f(0, 0, 1);
  glRasterPos2i(8, 0);
  mark(1);
  const GLfloat diffuse[4] = {0.2f, 0.9f, 0.4f, 0.6f};
  glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
  glRasterPos2i(16, 0);
  mark(1);
  glNormal3f(0.6f, 0, 0.8f);
  glRasterPos2i(24, 0);
  mark(1);
  const GLfloat emission[4] = {0.3f, 0, 0, 1};
  glMaterialfv(GL_FRONT, GL_EMISSION, emission);
  glRasterPos2i(32, 0);
  mark(1);
  glEnable(GL_COLOR_MATERIAL);
  glColor3f(0, 0, 1);
  glRasterPos2i(40, 0);
  mark(1);
  glRasterPos2i(40, 8);
  GLubyte img[8 * 8];
  for (int k = 0; k < 64; ++k) img[k] = 255;
  glDrawPixels(8, 8, GL_DEPTH_COMPONENT, GL_UNSIGNED_BYTE, img); /* the raster colour, depth 1 */
  log_error("lit raster position");
  return case_finish();
}
