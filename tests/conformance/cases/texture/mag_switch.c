/* The magnification/minification switch point c = 0.5 (GL 1.5 3.8.9): GL_LINEAR magnification
 * with GL_NEAREST_MIPMAP_NEAREST, on quads whose scale gives lambda 0.25, 0.45, 0.55 and 0.75
 * (texels per pixel 2^lambda). Below 0.5 the base level is filtered linearly. */
#include <math.h>

#include "tex_util.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 128, 32);
  tex_stage();
  tex_level_colours(32);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glEnable(GL_TEXTURE_2D);
  const float lambdas[4] = {0.25f, 0.45f, 0.55f, 0.75f};
  for (int k = 0; k < 4; ++k) {
    const float span = 32.0f * powf(2.0f, lambdas[k]) / 32.0f; /* texcoord range over 32 px */
    tex_quad(32.0f * (float)k, 0, 32.0f * (float)(k + 1), 32, 0.1f, 0.1f, 0.1f + span, 0.1f + span);
  }
  log_error("after drawing");
  return case_finish();
}
