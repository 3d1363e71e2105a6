/* The texture crossbar (GL 1.4 3.8.13): GL_TEXTUREn as a combine source. Unit 0 holds a red/
 * green checker, unit 1 a blue gradient; unit 1 combines TEXTURE0 with TEXTURE1 and with
 * PREVIOUS and PRIMARY_COLOR, and unit 0 reads unit 1's texel before unit 1 has run. */

#include "env_util.h"

static void two_unit_quad(float x, float y) {
  glBegin(GL_QUADS);
  glMultiTexCoord2f(GL_TEXTURE0, 0, 0);
  glMultiTexCoord2f(GL_TEXTURE1, 0, 0);
  glVertex2f(x, y);
  glMultiTexCoord2f(GL_TEXTURE0, 1, 0);
  glMultiTexCoord2f(GL_TEXTURE1, 1, 0);
  glVertex2f(x + 16, y);
  glMultiTexCoord2f(GL_TEXTURE0, 1, 1);
  glMultiTexCoord2f(GL_TEXTURE1, 1, 1);
  glVertex2f(x + 16, y + 16);
  glMultiTexCoord2f(GL_TEXTURE0, 0, 1);
  glMultiTexCoord2f(GL_TEXTURE1, 0, 1);
  glVertex2f(x, y + 16);
  glEnd();
}

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 32);
  tex_stage();
  GLuint t[2];
  glGenTextures(2, t);
  GLubyte img[4 * 4 * 4];
  const GLubyte red[4] = {220, 30, 30, 200}, green[4] = {30, 210, 60, 90};
  tex_checker(img, 4, 2, red, green);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, t[0]);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
  tex_params(GL_NEAREST, GL_NEAREST, GL_REPEAT);
  glEnable(GL_TEXTURE_2D);
  tex_gradient(img, 4);
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, t[1]);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
  tex_params(GL_NEAREST, GL_NEAREST, GL_REPEAT);
  glEnable(GL_TEXTURE_2D);
  glColor4f(0.5f, 0.5f, 1.0f, 0.75f);

  /* 1: unit 0 MODULATE, unit 1 = TEXTURE0 * TEXTURE1 (ignores PREVIOUS) */
  env_combine(GL_MODULATE, GL_MODULATE);
  env_rgb_args(GL_TEXTURE0, GL_SRC_COLOR, GL_TEXTURE1, GL_SRC_COLOR, GL_CONSTANT, GL_SRC_COLOR);
  env_alpha_args(GL_TEXTURE0, GL_SRC_ALPHA, GL_TEXTURE1, GL_SRC_ALPHA, GL_CONSTANT, GL_SRC_ALPHA);
  log_error("after unit 1 crossbar");
  two_unit_quad(0, 0);
  /* 2: unit 1 = INTERPOLATE(PREVIOUS, TEXTURE0, PRIMARY alpha) */
  env_combine(GL_INTERPOLATE, GL_ADD);
  env_rgb_args(GL_PREVIOUS, GL_SRC_COLOR, GL_TEXTURE0, GL_ONE_MINUS_SRC_COLOR, GL_PRIMARY_COLOR,
               GL_SRC_ALPHA);
  env_alpha_args(GL_PRIMARY_COLOR, GL_SRC_ALPHA, GL_TEXTURE0, GL_ONE_MINUS_SRC_ALPHA, GL_CONSTANT,
                 GL_SRC_ALPHA);
  two_unit_quad(16, 0);
  /* 3: unit 0 reads TEXTURE1 (the later unit's texel), unit 1 REPLACE with PREVIOUS */
  glActiveTexture(GL_TEXTURE0);
  env_combine(GL_SUBTRACT, GL_REPLACE);
  env_rgb_args(GL_TEXTURE1, GL_SRC_COLOR, GL_TEXTURE, GL_SRC_COLOR, GL_CONSTANT, GL_SRC_COLOR);
  env_alpha_args(GL_TEXTURE1, GL_SRC_ALPHA, GL_TEXTURE, GL_SRC_ALPHA, GL_CONSTANT, GL_SRC_ALPHA);
  glActiveTexture(GL_TEXTURE1);
  env_combine(GL_REPLACE, GL_REPLACE);
  env_rgb_args(GL_PREVIOUS, GL_SRC_COLOR, GL_TEXTURE, GL_SRC_COLOR, GL_CONSTANT, GL_SRC_COLOR);
  env_alpha_args(GL_PREVIOUS, GL_SRC_ALPHA, GL_TEXTURE, GL_SRC_ALPHA, GL_CONSTANT, GL_SRC_ALPHA);
  two_unit_quad(32, 0);
  /* 4: unit 1 = ADD_SIGNED(TEXTURE0, PRIMARY) with RGB_SCALE 2, unit 0 back to REPLACE */
  glActiveTexture(GL_TEXTURE0);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glActiveTexture(GL_TEXTURE1);
  env_combine(GL_ADD_SIGNED, GL_MODULATE);
  env_rgb_args(GL_TEXTURE0, GL_SRC_COLOR, GL_PRIMARY_COLOR, GL_SRC_COLOR, GL_CONSTANT,
               GL_SRC_COLOR);
  env_alpha_args(GL_TEXTURE0, GL_SRC_ALPHA, GL_PRIMARY_COLOR, GL_SRC_ALPHA, GL_CONSTANT,
                 GL_SRC_ALPHA);
  glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 2.0f);
  two_unit_quad(48, 0);
  /* second row: unit 0 disabled, so unit 1's TEXTURE0 source refers to a disabled unit (left
   * to the implementation by GL 1.4 3.8.13); only the PREVIOUS/PRIMARY parts are drawn */
  glActiveTexture(GL_TEXTURE0);
  glDisable(GL_TEXTURE_2D);
  glActiveTexture(GL_TEXTURE1);
  env_combine(GL_MODULATE, GL_REPLACE);
  env_rgb_args(GL_PREVIOUS, GL_SRC_COLOR, GL_TEXTURE, GL_SRC_COLOR, GL_CONSTANT, GL_SRC_COLOR);
  env_alpha_args(GL_PRIMARY_COLOR, GL_SRC_ALPHA, GL_TEXTURE, GL_SRC_ALPHA, GL_CONSTANT,
                 GL_SRC_ALPHA);
  glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 1.0f);
  two_unit_quad(0, 16);
  log_error("after drawing");
  GLint v;
  glGetTexEnviv(GL_TEXTURE_ENV, GL_SOURCE0_RGB, &v);
  log_int("unit 1 GL_SOURCE0_RGB", v);
  glActiveTexture(GL_TEXTURE0);
  glGetTexEnviv(GL_TEXTURE_ENV, GL_SOURCE0_RGB, &v);
  log_int("unit 0 GL_SOURCE0_RGB", v);
  return case_finish();
}
