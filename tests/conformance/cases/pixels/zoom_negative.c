/* Negative glPixelZoom factors: the image is mirrored about the raster position (x, y, or both),
 * with integer and fractional factors (integer positions, no group edge through a pixel centre). */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  GLubyte img[6 * 5 * 4];
  for (int i = 0; i < 30; ++i) {
    img[4 * i] = (GLubyte)(30 + 40 * (i % 6));
    img[4 * i + 1] = (GLubyte)(50 * (i / 6));
    img[4 * i + 2] = (GLubyte)(i == 0 ? 255 : 0);
    img[4 * i + 3] = 255;
  }
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  static const float zooms[6][2] = {{-1, 1}, {1, -1},        {-1, -1},
                                    {-2, 2}, {-1.4f, -2.4f}, {2.2f, -0.8f}};
  static const float pos[6][2] = {{20, 2}, {24, 20}, {60, 20}, {30, 30}, {62, 63}, {4, 60}};
  for (int i = 0; i < 6; ++i) {
    glPixelZoom(zooms[i][0], zooms[i][1]);
    glRasterPos2f(pos[i][0], pos[i][1]);
    glDrawPixels(6, 5, GL_RGBA, GL_UNSIGNED_BYTE, img);
  }
  log_error("glDrawPixels negative zoom");
  return case_finish();
}
