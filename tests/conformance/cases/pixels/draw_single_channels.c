/* glDrawPixels of one- and two-channel formats: GL_RED, GL_GREEN, GL_BLUE, GL_ALPHA, GL_LUMINANCE,
 * GL_LUMINANCE_ALPHA (missing colour channels are 0, a missing alpha 1, luminance goes to R, G and
 * B), each a strip over a grey clear. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 48, 16);
  case_pixel_projection();
  glClearColor(0.5f, 0.5f, 0.5f, 0.5f);
  glClear(GL_COLOR_BUFFER_BIT);
  GLubyte ramp[8 * 16 * 2];
  for (int i = 0; i < 8 * 16; ++i) {
    ramp[2 * i] = (GLubyte)(i * 2);
    ramp[2 * i + 1] = (GLubyte)(255 - i * 2);
  }
  GLubyte one[8 * 16];
  for (int i = 0; i < 8 * 16; ++i) one[i] = (GLubyte)(i * 2);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  static const GLenum fmts[5] = {GL_RED, GL_GREEN, GL_BLUE, GL_ALPHA, GL_LUMINANCE};
  for (int i = 0; i < 5; ++i) {
    glRasterPos2i(i * 8, 0);
    glDrawPixels(8, 16, fmts[i], GL_UNSIGNED_BYTE, one);
  }
  glRasterPos2i(40, 0);
  glDrawPixels(8, 16, GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, ramp);
  log_error("glDrawPixels");
  GLubyte px[4];
  for (int i = 0; i < 6; ++i) {
    glReadPixels(i * 8 + 3, 7, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    log_bytes("pixel", 4, px);
  }
  return case_finish();
}
