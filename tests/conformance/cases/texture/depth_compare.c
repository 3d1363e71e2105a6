/* Depth textures with GL_TEXTURE_COMPARE_MODE (GL 1.4 3.8.14): a 4x4 GL_DEPTH_COMPONENT ramp
 * compared with r from 0 to 1 across each quad. Left: LEQUAL as LUMINANCE, NEAREST; middle:
 * GEQUAL as INTENSITY, LINEAR (the filter averages the comparisons); right: no comparison,
 * DEPTH_TEXTURE_MODE ALPHA. */
#include "tex_util.h"

static void quad(float x) {
  tex_quad_r(x, 0, x + 32, 32, 0, 1);
}

int main(int argc, char** argv) {
  case_init(argc, argv, 96, 32);
  tex_stage();
  GLfloat d[16];
  for (int k = 0; k < 16; ++k) d[k] = (float)((k * 5) % 16) / 15.0f;
  glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 4, 4, 0, GL_DEPTH_COMPONENT, GL_FLOAT, d);
  log_error("depth upload");
  glEnable(GL_TEXTURE_2D);
  tex_params(GL_NEAREST, GL_NEAREST, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
  glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_LUMINANCE);
  quad(0);
  tex_params(GL_LINEAR, GL_LINEAR, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_GEQUAL);
  glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_INTENSITY);
  quad(32);
  tex_params(GL_NEAREST, GL_NEAREST, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_NONE);
  glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_ALPHA);
  quad(64);
  GLint v[3];
  glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, &v[0]);
  glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, &v[1]);
  glGetTexParameteriv(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, &v[2]);
  log_ints("COMPARE_MODE COMPARE_FUNC DEPTH_TEXTURE_MODE", 3, v);
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_DEPTH_SIZE, &v[0]);
  log_int("depth size nonzero", v[0] > 0);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_ZERO);
  log_error("compare func GL_ZERO");
  return case_finish();
}
