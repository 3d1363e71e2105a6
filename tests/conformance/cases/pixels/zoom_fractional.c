/* Fractional glPixelZoom below 1: groups whose zoomed rectangle holds no pixel centre produce no
 * fragment, so the image is decimated (0.4, 0.6, 0.8 and mixed with negative; integer positions,
 * no group edge through a pixel centre). */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 32);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  static GLubyte img[32 * 32];
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) img[y * 32 + x] = (GLubyte)(((x ^ y) & 1) ? 255 : (x * 8));
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  static const float zooms[4][2] = {{0.4f, 0.4f}, {0.6f, 0.8f}, {0.8f, 0.6f}, {-0.4f, 0.6f}};
  static const float pos[4][2] = {{0, 0}, {16, 0}, {33, 1}, {63, 2}};
  for (int i = 0; i < 4; ++i) {
    glPixelZoom(zooms[i][0], zooms[i][1]);
    glRasterPos2f(pos[i][0], pos[i][1]);
    glDrawPixels(32, 32, GL_LUMINANCE, GL_UNSIGNED_BYTE, img);
  }
  log_error("glDrawPixels fractional zoom");
  return case_finish();
}
