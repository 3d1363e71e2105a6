/* Initial texture environment state of every unit (GL 1.5 table 6.21) and that each unit
 * keeps its own: setting unit 2 leaves units 0, 1 and 3 at their defaults. */

#include "env_util.h"

static const GLenum int_pnames[] = {
    GL_TEXTURE_ENV_MODE, GL_COMBINE_RGB,   GL_COMBINE_ALPHA,  GL_SOURCE0_RGB,    GL_SOURCE1_RGB,
    GL_SOURCE2_RGB,      GL_SOURCE0_ALPHA, GL_SOURCE1_ALPHA,  GL_SOURCE2_ALPHA,  GL_OPERAND0_RGB,
    GL_OPERAND1_RGB,     GL_OPERAND2_RGB,  GL_OPERAND0_ALPHA, GL_OPERAND1_ALPHA, GL_OPERAND2_ALPHA};

static void dump_unit(int u) {
  glActiveTexture(GL_TEXTURE0 + (GLenum)u);
  GLint v[15];
  for (int i = 0; i < 15; ++i) glGetTexEnviv(GL_TEXTURE_ENV, int_pnames[i], &v[i]);
  log_ints("mode, combine rgb/alpha, sources, operands", 15, v);
  GLfloat f[6];
  glGetTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, f);
  glGetTexEnvfv(GL_TEXTURE_ENV, GL_RGB_SCALE, &f[4]);
  glGetTexEnvfv(GL_TEXTURE_ENV, GL_ALPHA_SCALE, &f[5]);
  log_floats("env colour, rgb scale, alpha scale", 6, f);
  GLint c[4];
  glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, c);
  log_ints("env colour as integers", 4, c);
}

int main(int argc, char** argv) {
  case_init(argc, argv, 8, 8);
  GLint n;
  glGetIntegerv(GL_MAX_TEXTURE_UNITS, &n);
  log_int("GL_MAX_TEXTURE_UNITS >= 4", n >= 4);
  for (int u = 0; u < 4; ++u) dump_unit(u);
  glActiveTexture(GL_TEXTURE2);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
  glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_DOT3_RGBA);
  glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE2_ALPHA, GL_TEXTURE3);
  glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND1_RGB, GL_ONE_MINUS_SRC_ALPHA);
  const GLfloat col[4] = {0.1f, 0.2f, 0.3f, 0.4f};
  glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, col);
  glTexEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, 2.0f);
  log_error("after setting unit 2");
  for (int u = 0; u < 4; ++u) dump_unit(u);
  GLint active;
  glGetIntegerv(GL_ACTIVE_TEXTURE, &active);
  log_int("GL_ACTIVE_TEXTURE", active);
  return case_finish();
}
