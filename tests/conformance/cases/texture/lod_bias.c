/* GL_TEXTURE_LOD_BIAS of the texture unit (GL 1.4 3.8.8, glTexEnv GL_TEXTURE_FILTER_CONTROL):
 * floors with LINEAR_MIPMAP_NEAREST and bias 0, +1.5 and -1. */
#include "tex_util.h"

static void floor_in(int x, float bias) {
  glViewport(x, 0, 64, 64);
  glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, bias);
  tex_floor(6);
}

int main(int argc, char** argv) {
  tex_mip_floor_stage(argc, argv, 192, 64, GL_LINEAR_MIPMAP_NEAREST);
  floor_in(0, 0);
  floor_in(64, 1.5f);
  floor_in(128, -1);
  GLfloat b;
  glGetTexEnvfv(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, &b);
  log_float("GL_TEXTURE_LOD_BIAS", b);
  log_error("after drawing");
  return case_finish();
}
