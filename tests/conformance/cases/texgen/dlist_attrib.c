/* Texgen state in display lists (executed, not compiled: the eye plane takes the modelview at
 * execution) and on the attribute stack (GL_TEXTURE_BIT saves modes and planes, GL_ENABLE_BIT
 * the enables; GL 1.5 5.4, 6.1.14). */

#include "gen_util.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 96, 48);
  gen_stage();
  gen_texture();
  GLuint list = glGenLists(1);
  const GLfloat ps[4] = {0.5113f, 0.2037f, 0.0071f, 0.4937f},
                pt[4] = {0.1031f, 0.4969f, 0.0093f, 0.5077f};
  glNewList(list, GL_COMPILE);
  gen_coord(GL_S, GL_EYE_LINEAR, ps);
  gen_coord(GL_T, GL_EYE_LINEAR, pt);
  glEndList();
  log_int("S enabled after compile", glIsEnabled(GL_TEXTURE_GEN_S));
  glPushMatrix();
  glTranslatef(0.5f, 0, 0);
  glCallList(list); /* planes under the translation */
  glPopMatrix();
  GLfloat got[4];
  glGetTexGenfv(GL_S, GL_EYE_PLANE, got);
  log_floats("S eye plane from the list", 4, got);
  glViewport(0, 0, 48, 48);
  case_grid(4);
  glPushAttrib(GL_TEXTURE_BIT | GL_ENABLE_BIT);
  glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
  const GLfloat other[4] = {2, 0, 0, 0};
  glTexGenfv(GL_S, GL_EYE_PLANE, other);
  glDisable(GL_TEXTURE_GEN_T);
  glPopAttrib();
  log_error("after the stack");
  GLint m;
  glGetTexGeniv(GL_S, GL_TEXTURE_GEN_MODE, &m);
  log_int("S mode restored", m);
  glGetTexGenfv(GL_S, GL_EYE_PLANE, got);
  log_floats("S eye plane restored", 4, got);
  log_int("T enabled restored", glIsEnabled(GL_TEXTURE_GEN_T));
  glViewport(48, 0, 48, 48);
  case_grid(4); /* the same picture as the left one */
  return case_finish();
}
