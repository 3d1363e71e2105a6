/* glDrawPixels of GL_UNSIGNED_BYTE images in GL_RGBA, GL_RGB, GL_BGR and GL_BGRA at four raster
 * positions (one each quadrant), and the pixels read back. */
#include "case.h"

static GLubyte img[16 * 16 * 4];

static void fill(int comps) {
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x)
      for (int c = 0; c < comps; ++c)
        img[(y * 16 + x) * comps + c] = (GLubyte)(c == 0   ? x * 16
                                                  : c == 1 ? y * 16
                                                  : c == 2 ? 200 - 8 * x
                                                           : 255 - 4 * y);
}

int main(int argc, char** argv) {
  case_init(argc, argv, 32, 32);
  case_pixel_projection();
  glClearColor(0.1f, 0.1f, 0.1f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  static const GLenum fmts[4] = {GL_RGBA, GL_RGB, GL_BGR, GL_BGRA};
  static const int comps[4] = {4, 3, 3, 4};
  for (int i = 0; i < 4; ++i) {
    fill(comps[i]);
    glRasterPos2i((i % 2) * 16, (i / 2) * 16);
    glDrawPixels(16, 16, fmts[i], GL_UNSIGNED_BYTE, img);
    log_error("glDrawPixels");
  }
  GLubyte px[16];
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(3, 5, 4, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
  log_bytes("RGBA at (3,5)", 16, px);
  glReadPixels(19, 21, 4, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
  log_bytes("BGRA at (19,21)", 16, px);
  return case_finish();
}
