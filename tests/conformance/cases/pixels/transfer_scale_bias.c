/* Pixel transfer scale and bias on glDrawPixels: per-channel GL_*_SCALE and GL_*_BIAS, results
 * clamped to [0,1]; the queried values. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 32, 16);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  GLubyte img[8 * 16 * 4];
  for (int i = 0; i < 8 * 16; ++i) {
    img[4 * i] = (GLubyte)(i * 2);
    img[4 * i + 1] = (GLubyte)(255 - i * 2);
    img[4 * i + 2] = 128;
    img[4 * i + 3] = 255;
  }
  glRasterPos2i(0, 0);
  glDrawPixels(8, 16, GL_RGBA, GL_UNSIGNED_BYTE, img);
  glPixelTransferf(GL_RED_SCALE, 2.0f);
  glPixelTransferf(GL_GREEN_BIAS, -0.25f);
  glRasterPos2i(8, 0);
  glDrawPixels(8, 16, GL_RGBA, GL_UNSIGNED_BYTE, img);
  glPixelTransferf(GL_BLUE_SCALE, -1.0f);
  glPixelTransferf(GL_BLUE_BIAS, 1.0f);
  glPixelTransferf(GL_ALPHA_SCALE, 0.5f);
  glRasterPos2i(16, 0);
  glDrawPixels(8, 16, GL_RGBA, GL_UNSIGNED_BYTE, img);
  glPixelTransferi(GL_RED_SCALE, 0);
  glPixelTransferf(GL_RED_BIAS, 0.75f);
  glRasterPos2i(24, 0);
  glDrawPixels(8, 16, GL_LUMINANCE, GL_UNSIGNED_BYTE, img);
  log_error("glDrawPixels with transfer");
  static const GLenum names[8] = {GL_RED_SCALE, GL_GREEN_SCALE, GL_BLUE_SCALE, GL_ALPHA_SCALE,
                                  GL_RED_BIAS,  GL_GREEN_BIAS,  GL_BLUE_BIAS,  GL_ALPHA_BIAS};
  GLfloat v[8];
  for (int i = 0; i < 8; ++i) glGetFloatv(names[i], &v[i]);
  log_floats("scale and bias", 8, v);
  GLubyte px[4];
  glReadPixels(20, 5, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
  log_bytes("pixel (20,5)", 4, px);
  return case_finish();
}
