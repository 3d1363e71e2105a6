/* GL_TEXTURE_MIN_LOD and GL_TEXTURE_MAX_LOD clamp lambda (GL 1.5 3.8.8): three floors side by
 * side with LINEAR_MIPMAP_LINEAR: unclamped, MIN_LOD 2.5, MAX_LOD 1.5. */
#include "tex_util.h"

static void floor_in(int x, float minLod, float maxLod) {
  glViewport(x, 0, 64, 64);
  glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, minLod);
  glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD, maxLod);
  tex_floor(6);
}

int main(int argc, char** argv) {
  tex_mip_floor_stage(argc, argv, 192, 64, GL_LINEAR_MIPMAP_LINEAR);
  GLfloat v[2];
  glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, &v[0]);
  glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD, &v[1]);
  log_floats("initial MIN_LOD MAX_LOD", 2, v);
  floor_in(0, -1000, 1000);
  floor_in(64, 2.5f, 1000);
  floor_in(128, -1000, 1.5f);
  glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, &v[0]);
  glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD, &v[1]);
  log_floats("last MIN_LOD MAX_LOD", 2, v);
  log_error("after drawing");
  return case_finish();
}
