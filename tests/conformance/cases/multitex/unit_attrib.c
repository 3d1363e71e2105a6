/* Per-unit state on the attribute stacks (GL 1.5 6.1.14): GL_ENABLE_BIT saves every unit's
 * texture and texgen enables, GL_TEXTURE_BIT every unit's bindings, env and texgen state and
 * the active unit, GL_TRANSFORM_BIT the matrix mode; texture matrices are on their own
 * stacks, not in any group. */
#include "../texture/tex_util.h"

static void dump(const char* what) {
  for (int u = 0; u < 4; ++u) {
    glActiveTexture(GL_TEXTURE0 + (GLenum)u);
    GLint v[6];
    v[0] = glIsEnabled(GL_TEXTURE_1D);
    v[1] = glIsEnabled(GL_TEXTURE_2D);
    v[2] = glIsEnabled(GL_TEXTURE_GEN_S);
    v[3] = glIsEnabled(GL_TEXTURE_GEN_Q);
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &v[4]);
    glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &v[5]);
    log_ints(what, 6, v);
    GLfloat m[16];
    glGetFloatv(GL_TEXTURE_MATRIX, m);
    log_floats("texture matrix", 16, m);
  }
  glActiveTexture(GL_TEXTURE0);
}

int main(int argc, char** argv) {
  case_init(argc, argv, 8, 8);
  GLuint t[4];
  glGenTextures(4, t);
  for (int u = 0; u < 4; ++u) {
    glActiveTexture(GL_TEXTURE0 + (GLenum)u);
    glBindTexture(GL_TEXTURE_2D, t[u]);
    if (u & 1) glEnable(GL_TEXTURE_2D);
    if (u >= 2) glEnable(GL_TEXTURE_GEN_S);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, u == 3 ? GL_ADD : GL_MODULATE);
  }
  glActiveTexture(GL_TEXTURE1);
  glMatrixMode(GL_TEXTURE);
  glTranslatef(1, 2, 3);
  dump("1D, 2D, gen S, gen Q, binding, env before");
  glPushAttrib(GL_ENABLE_BIT | GL_TEXTURE_BIT | GL_TRANSFORM_BIT);
  for (int u = 0; u < 4; ++u) {
    glActiveTexture(GL_TEXTURE0 + (GLenum)u);
    glDisable(GL_TEXTURE_2D);
    glEnable(GL_TEXTURE_1D);
    glEnable(GL_TEXTURE_GEN_Q);
    glBindTexture(GL_TEXTURE_2D, 0);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL);
    glMatrixMode(GL_TEXTURE);
    glScalef(2, 2, 2);
  }
  glMatrixMode(GL_MODELVIEW);
  dump("changed");
  glPopAttrib();
  log_error("after the pop");
  GLint v[2];
  glGetIntegerv(GL_ACTIVE_TEXTURE, &v[0]);
  glGetIntegerv(GL_MATRIX_MODE, &v[1]);
  log_ints("active unit, matrix mode after pop", 2, v);
  dump("restored");
  return case_finish();
}
