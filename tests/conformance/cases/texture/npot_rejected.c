/* Non-power-of-two images (GL 1.5 3.8.1): without ARB_texture_non_power_of_two a width,
 * height or depth that is not 2^k + 2*border is GL_INVALID_VALUE and leaves the level as it
 * was, so the second quad still shows the 4x4 image uploaded first. glCopyTexImage checks
 * the same sizes. */
#include "tex_util.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 32);
  tex_stage();
  GLubyte img[6 * 6 * 4];
  tex_gradient(img, 6);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
  tex_params(GL_NEAREST, GL_NEAREST, GL_REPEAT);
  glEnable(GL_TEXTURE_2D);
  tex_quad(0, 0, 32, 32, 0, 0, 1, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 6, 6, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
  log_error("6x6");
  GLint w;
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &w);
  log_int("width after 6x6", w);
  tex_quad(32, 0, 64, 32, 0, 0, 1, 1);
  glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 3, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
  log_error("1D width 3");
  glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 4, 4, 3, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
  log_error("3D depth 3");
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 6, 6, 1, GL_RGBA, GL_UNSIGNED_BYTE, img);
  log_error("6x6 with border 1 (4 + 2)");
  glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 0, 0, 12, 16, 0);
  log_error("glCopyTexImage2D 12x16");
  glCopyTexImage1D(GL_TEXTURE_1D, 0, GL_RGB, 0, 0, 5, 0);
  log_error("glCopyTexImage1D 5");
  return case_finish();
}
