/* glPixelZoom with integer and non-integer positive factors: each group covers the pixels whose
 * centres lie in its zoomed rectangle. Integer raster positions and factors whose group edges
 * never pass through a pixel centre (1.2, 1.4, 2.4, ...); exact ties and fractional raster
 * positions are in zoom_ties. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  GLubyte img[5 * 4 * 3];
  for (int i = 0; i < 20; ++i) {
    img[3 * i] = (GLubyte)(40 + 50 * (i % 5));
    img[3 * i + 1] = (GLubyte)(60 * (i / 5));
    img[3 * i + 2] = (GLubyte)((i % 2) * 255);
  }
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  static const float zooms[6][2] = {{2, 2}, {3, 1},       {1.4f, 2.4f},
                                    {4, 4}, {1.2f, 1.6f}, {2.6f, 3.2f}};
  static const float pos[6][2] = {{1, 1}, {20, 3}, {41, 2}, {2, 31}, {30, 31}, {44, 40}};
  for (int i = 0; i < 6; ++i) {
    glPixelZoom(zooms[i][0], zooms[i][1]);
    glRasterPos2f(pos[i][0], pos[i][1]);
    glDrawPixels(5, 4, GL_RGB, GL_UNSIGNED_BYTE, img);
  }
  log_error("glDrawPixels zoomed");
  GLfloat z[2];
  glGetFloatv(GL_ZOOM_X, &z[0]);
  glGetFloatv(GL_ZOOM_Y, &z[1]);
  log_floats("zoom", 2, z);
  return case_finish();
}
