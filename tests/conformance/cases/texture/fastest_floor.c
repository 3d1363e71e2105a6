/* GL_PERSPECTIVE_CORRECTION_HINT GL_FASTEST on a textured perspective floor with
 * LINEAR_MIPMAP_LINEAR (GL 1.5 3.5.1 and 5.6: the hint lets the implementation interpolate
 * texture coordinates without the perspective divide). Left half NICEST, right half FASTEST. */
#include "tex_util.h"

int main(int argc, char** argv) {
  tex_mip_floor_stage(argc, argv, 128, 64, GL_LINEAR_MIPMAP_LINEAR);
  glViewport(0, 0, 64, 64);
  glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_NICEST);
  tex_floor(4);
  glViewport(64, 0, 64, 64);
  glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_FASTEST);
  tex_floor(4);
  GLint v;
  glGetIntegerv(GL_PERSPECTIVE_CORRECTION_HINT, &v);
  log_int("GL_PERSPECTIVE_CORRECTION_HINT", v);
  return case_finish();
}
