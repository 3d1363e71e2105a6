/* Texture environment state in display lists (GL 1.5 5.4): glTexEnv and glActiveTexture are
 * compiled and take effect when the list runs, not when it is compiled; the draw inside the
 * list uses the state set before it in the list. */

#include "env_util.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 32);
  tex_stage();
  GLuint t[6];
  env_format_textures(t);
  glBindTexture(GL_TEXTURE_2D, t[5]);
  glEnable(GL_TEXTURE_2D);
  glColor4f(0.6f, 0.8f, 0.3f, 0.5f);
  GLuint list = glGenLists(2);
  glNewList(list, GL_COMPILE);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_BLEND);
  const GLfloat col[4] = {0.9f, 0.1f, 0.6f, 0.3f};
  glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, col);
  env_quad(16, 0);
  glEndList();
  glNewList(list + 1, GL_COMPILE_AND_EXECUTE);
  env_combine(GL_ADD_SIGNED, GL_SUBTRACT);
  env_rgb_args(GL_TEXTURE, GL_SRC_COLOR, GL_PRIMARY_COLOR, GL_SRC_COLOR, GL_CONSTANT, GL_SRC_COLOR);
  env_alpha_args(GL_TEXTURE, GL_SRC_ALPHA, GL_PRIMARY_COLOR, GL_SRC_ALPHA, GL_CONSTANT,
                 GL_SRC_ALPHA);
  glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 2.0f);
  glEndList();
  log_error("after compiling");
  GLint m;
  glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &m);
  log_int("mode after compile-and-execute", m);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  env_quad(0, 0); /* MODULATE: the first list has not run yet */
  glCallList(list);
  glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &m);
  log_int("mode after first list", m);
  env_quad(32, 0); /* BLEND with the list's colour */
  glCallList(list + 1);
  env_quad(48, 0); /* combine */
  glGetTexEnviv(GL_TEXTURE_ENV, GL_COMBINE_RGB, &m);
  log_int("combine rgb after second list", m);
  GLfloat s;
  glGetTexEnvfv(GL_TEXTURE_ENV, GL_RGB_SCALE, &s);
  log_float("rgb scale", s);
  /* a list that switches units: the unit active at execution time matters */
  glNewList(list, GL_COMPILE);
  glActiveTexture(GL_TEXTURE1);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL);
  glActiveTexture(GL_TEXTURE0);
  glEndList();
  glCallList(list);
  glActiveTexture(GL_TEXTURE1);
  glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &m);
  log_int("unit 1 mode from the list", m);
  glActiveTexture(GL_TEXTURE0);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  env_quad(0, 16);
  log_error("after drawing");
  return case_finish();
}
