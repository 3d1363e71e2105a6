/* glPushAttrib(GL_TEXTURE_BIT) saves every unit's environment (mode, colour, combine state)
 * and the active unit; glPopAttrib restores them (GL 1.5 6.1.14, table 6.21). */

#include "env_util.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 48, 16);
  tex_stage();
  GLuint t[6];
  env_format_textures(t);
  glBindTexture(GL_TEXTURE_2D, t[5]);
  glEnable(GL_TEXTURE_2D);
  glColor4f(0.6f, 0.8f, 0.3f, 0.5f);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_BLEND);
  const GLfloat col[4] = {0.9f, 0.1f, 0.6f, 0.3f};
  glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, col);
  glActiveTexture(GL_TEXTURE3);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_ADD);
  glActiveTexture(GL_TEXTURE0);
  env_quad(0, 0);
  glPushAttrib(GL_TEXTURE_BIT);
  env_combine(GL_SUBTRACT, GL_ADD);
  glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 4.0f);
  const GLfloat col2[4] = {0.0f, 0.5f, 1.0f, 1.0f};
  glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, col2);
  env_quad(16, 0);
  glActiveTexture(GL_TEXTURE3);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glPopAttrib();
  log_error("after the stack");
  GLint v[4];
  glGetIntegerv(GL_ACTIVE_TEXTURE, &v[0]);
  glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &v[1]);
  glGetTexEnviv(GL_TEXTURE_ENV, GL_COMBINE_RGB, &v[2]);
  glActiveTexture(GL_TEXTURE3);
  glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &v[3]);
  glActiveTexture(GL_TEXTURE0);
  log_ints("active unit, unit 0 mode, unit 0 combine rgb, unit 3 mode", 4, v);
  GLfloat f[5];
  glGetTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, f);
  glGetTexEnvfv(GL_TEXTURE_ENV, GL_RGB_SCALE, &f[4]);
  log_floats("unit 0 env colour, rgb scale", 5, f);
  env_quad(32, 0); /* BLEND again */
  return case_finish();
}
