/* GL_TEXTURE_BASE_LEVEL and GL_TEXTURE_MAX_LEVEL (GL 1.5 3.8.8, 3.8.10): floors with
 * NEAREST_MIPMAP_LINEAR over levels 0.., base 2, max 1, and base 1 with max 3; a base level
 * beyond the defined levels makes the texture incomplete (untextured floor). */
#include "tex_util.h"

static void floor_in(int x, int base, int max) {
  glViewport(x, 0, 48, 48);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, base);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, max);
  tex_floor(6);
}

int main(int argc, char** argv) {
  tex_mip_floor_stage(argc, argv, 192, 48, GL_NEAREST_MIPMAP_LINEAR);
  GLint v[2];
  glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, &v[0]);
  glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, &v[1]);
  log_ints("initial BASE_LEVEL MAX_LEVEL", 2, v);
  floor_in(0, 0, 1000);
  floor_in(48, 2, 1000);
  floor_in(96, 1, 3);
  floor_in(144, 9, 1000);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, -1);
  log_error("BASE_LEVEL -1");
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, -1);
  log_error("MAX_LEVEL -1");
  glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, &v[0]);
  glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, &v[1]);
  log_ints("last BASE_LEVEL MAX_LEVEL", 2, v);
  return case_finish();
}
