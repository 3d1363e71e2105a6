/* Pixel transfer on upload (GL 1.5 3.6.5, 3.8.1): GL_RED_SCALE 0.6, GL_GREEN_BIAS 0.25 and
 * GL_ALPHA_SCALE 2 apply to glTexImage2D and glTexSubImage2D, and are clamped before the
 * store; the result is drawn and read back. */
#include "tex_util.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 32);
  tex_stage();
  GLubyte img[4 * 4 * 4];
  tex_gradient(img, 4);
  for (int k = 0; k < 16; ++k) img[4 * k + 3] = (GLubyte)(k * 16);
  glPixelTransferf(GL_RED_SCALE, 0.6f);
  glPixelTransferf(GL_GREEN_BIAS, 0.25f);
  glPixelTransferf(GL_ALPHA_SCALE, 2);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
  glPixelTransferf(GL_RED_SCALE, 1);
  glPixelTransferf(GL_GREEN_BIAS, 0);
  glPixelTransferf(GL_ALPHA_SCALE, 1);
  glPixelTransferf(GL_BLUE_BIAS, -0.4f);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 2, 2, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, img);
  glPixelTransferf(GL_BLUE_BIAS, 0);
  log_error("uploads");
  tex_params(GL_NEAREST, GL_NEAREST, GL_REPEAT);
  glEnable(GL_TEXTURE_2D);
  tex_quad(0, 0, 32, 32, 0, 0, 1, 1);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  tex_quad(32, 0, 64, 32, 0, 0, 1, 1);
  GLubyte back[64];
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, back);
  log_bytes("texels", 64, back);
  return case_finish();
}
