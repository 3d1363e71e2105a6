/* Initial texgen state of every unit (GL 1.5 table 6.17: EYE_LINEAR, planes (1,0,0,0),
 * (0,1,0,0), (0,0,0,0), (0,0,0,0), disabled), and that texgen state is per unit. */

#include "gen_util.h"

static void dump_unit(int u) {
  glActiveTexture(GL_TEXTURE0 + (GLenum)u);
  for (int c = 0; c < 4; ++c) {
    GLint m;
    GLfloat obj[4], eye[4];
    glGetTexGeniv(GL_S + (GLenum)c, GL_TEXTURE_GEN_MODE, &m);
    glGetTexGenfv(GL_S + (GLenum)c, GL_OBJECT_PLANE, obj);
    glGetTexGenfv(GL_S + (GLenum)c, GL_EYE_PLANE, eye);
    log_int("mode", m);
    log_floats("object plane", 4, obj);
    log_floats("eye plane", 4, eye);
    log_int("enabled", glIsEnabled(GL_TEXTURE_GEN_S + (GLenum)c));
  }
}

int main(int argc, char** argv) {
  case_init(argc, argv, 8, 8);
  for (int u = 0; u < 4; ++u) dump_unit(u);
  glActiveTexture(GL_TEXTURE1);
  glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
  glEnable(GL_TEXTURE_GEN_R);
  glMatrixMode(GL_MODELVIEW);
  glTranslatef(1, 2, 3);
  const GLfloat p[4] = {1, 1, 1, 1};
  glTexGenfv(GL_Q, GL_EYE_PLANE, p);
  glTexGenfv(GL_Q, GL_OBJECT_PLANE, p);
  log_error("after setting unit 1");
  for (int u = 0; u < 4; ++u) dump_unit(u);
  return case_finish();
}
