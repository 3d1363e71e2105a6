/* glTexEnv errors (GL 1.5 3.8.13, 2.5): bad target, bad pname, bad values for the mode, the
 * combine functions, sources, operands and scales; each is rejected and changes nothing. */

#include "env_util.h"

static void try_i(const char* what, GLenum pname, GLint v) {
  glTexEnvi(GL_TEXTURE_ENV, pname, v);
  log_error(what);
}

int main(int argc, char** argv) {
  case_init(argc, argv, 8, 8);
  glTexEnvi(GL_TEXTURE_2D, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  log_error("target GL_TEXTURE_2D");
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_WRAP_S, GL_REPEAT);
  log_error("pname GL_TEXTURE_WRAP_S");
  try_i("mode GL_ZERO", GL_TEXTURE_ENV_MODE, GL_ZERO);
  try_i("mode GL_TEXTURE", GL_TEXTURE_ENV_MODE, GL_TEXTURE);
  try_i("COMBINE_RGB GL_BLEND", GL_COMBINE_RGB, GL_BLEND);
  try_i("COMBINE_ALPHA GL_DOT3_RGB", GL_COMBINE_ALPHA, GL_DOT3_RGB);
  try_i("COMBINE_ALPHA GL_DOT3_RGBA", GL_COMBINE_ALPHA, GL_DOT3_RGBA);
  try_i("SOURCE1_ALPHA GL_TEXTURE0 + 32", GL_SOURCE1_ALPHA, GL_TEXTURE0 + 32);
  try_i("OPERAND0_RGB GL_ZERO", GL_OPERAND0_RGB, GL_ZERO);
  try_i("OPERAND1_ALPHA GL_SRC_COLOR", GL_OPERAND1_ALPHA, GL_SRC_COLOR);
  try_i("OPERAND2_ALPHA GL_ONE_MINUS_SRC_COLOR", GL_OPERAND2_ALPHA, GL_ONE_MINUS_SRC_COLOR);
  glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 3.0f);
  log_error("RGB_SCALE 3");
  glTexEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, 0.5f);
  log_error("ALPHA_SCALE 0.5");
  glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 4.0f);
  log_error("RGB_SCALE 4");
  const GLfloat big[4] = {2.0f, -1.0f, 0.5f, 7.0f};
  glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, big);
  log_error("ENV_COLOR out of range");
  GLfloat c[4];
  glGetTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, c);
  log_floats("ENV_COLOR (clamped)", 4, c);
  GLint v[6];
  glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &v[0]);
  glGetTexEnviv(GL_TEXTURE_ENV, GL_COMBINE_RGB, &v[1]);
  glGetTexEnviv(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, &v[2]);
  glGetTexEnviv(GL_TEXTURE_ENV, GL_SOURCE0_RGB, &v[3]);
  glGetTexEnviv(GL_TEXTURE_ENV, GL_OPERAND0_RGB, &v[4]);
  glGetTexEnviv(GL_TEXTURE_ENV, GL_OPERAND1_ALPHA, &v[5]);
  log_ints("mode, combine rgb/alpha, source0 rgb, operand0 rgb, operand1 alpha", 6, v);
  GLfloat s[2];
  glGetTexEnvfv(GL_TEXTURE_ENV, GL_RGB_SCALE, &s[0]);
  glGetTexEnvfv(GL_TEXTURE_ENV, GL_ALPHA_SCALE, &s[1]);
  log_floats("RGB_SCALE, ALPHA_SCALE", 2, s);
  glGetTexEnviv(GL_TEXTURE_2D, GL_TEXTURE_ENV_MODE, &v[0]);
  log_error("glGetTexEnv bad target");
  glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_GEN_MODE, &v[0]);
  log_error("glGetTexEnv bad pname");
  glClientActiveTexture(GL_TEXTURE0 + 32);
  log_error("glClientActiveTexture(GL_TEXTURE0 + 32)");
  glBegin(GL_POINTS);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_ADD);
  glEnd();
  log_error("glTexEnv inside glBegin");
  return case_finish();
}
