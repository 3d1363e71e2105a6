/* glPixelZoom from raster positions with fractional parts and with factors whose group edges pass
 * exactly through pixel centres (1.5, 2.5, 1.25, 0.5): GL 1.5 3.6.5 uses the raster position as
 * it is and gives a centre on a group's left or bottom edge to that group. */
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
  static const float zooms[6][2] = {{2, 2},       {3, 1},         {1.5f, 2.5f},
                                    {0.5f, 0.5f}, {1.25f, 1.75f}, {2.6f, 3.3f}};
  static const float pos[6][2] = {{1, 1},        {20.3f, 2.6f},    {40.5f, 1.5f},
                                  {2.2f, 30.7f}, {30.49f, 30.51f}, {44.0f, 40.0f}};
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
