/* Texture objects (GL 1.5 3.8.12): names, binding, a name keeps its target, deleting a
 * bound texture reverts to the default, glIsTexture, priorities and residency. */

#include "tex_util.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 32, 16);
  tex_stage();
  GLuint t[3];
  glGenTextures(3, t);
  log_int("distinct names", t[0] != t[1] && t[1] != t[2] && t[0] != 0);
  log_int("IsTexture before bind", glIsTexture(t[0]));
  glBindTexture(GL_TEXTURE_2D, t[0]);
  log_int("IsTexture after bind", glIsTexture(t[0]));
  GLint b;
  glGetIntegerv(GL_TEXTURE_BINDING_2D, &b);
  log_int("binding is the name", (GLuint)b == t[0]);
  const GLubyte red[4] = {255, 0, 0, 255}, blue[4] = {0, 0, 255, 255};
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, red);
  tex_params(GL_NEAREST, GL_NEAREST, GL_REPEAT);
  glBindTexture(GL_TEXTURE_2D, 0);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, blue);
  tex_params(GL_NEAREST, GL_NEAREST, GL_REPEAT);
  glBindTexture(GL_TEXTURE_1D, t[0]);
  log_error("binding a 2D name to TEXTURE_1D");
  glBindTexture(GL_TEXTURE_2D, t[0]);
  glEnable(GL_TEXTURE_2D);
  tex_quad(0, 0, 16, 16, 0, 0, 1, 1);
  glDeleteTextures(1, &t[0]);
  glGetIntegerv(GL_TEXTURE_BINDING_2D, &b);
  log_int("binding after delete", b);
  log_int("IsTexture after delete", glIsTexture(t[0]));
  tex_quad(16, 0, 32, 16, 0, 0, 1, 1); /* the default texture: blue */
  glBindTexture(GL_TEXTURE_3D, t[1]);
  const GLfloat prio[2] = {0.25f, 3.0f};
  glPrioritizeTextures(2, &t[1], prio);
  GLfloat p;
  glGetTexParameterfv(GL_TEXTURE_3D, GL_TEXTURE_PRIORITY, &p);
  log_float("priority", p);
  GLboolean res[2] = {7, 7};
  log_int("resident of a bound name", glAreTexturesResident(1, &t[1], res));
  glAreTexturesResident(1, &t[2], res);
  log_error("AreTexturesResident of an unbound name");
  glGenTextures(-1, t);
  log_error("GenTextures -1");
  glDeleteTextures(-1, t);
  log_error("DeleteTextures -1");
  glBindTexture(GL_TEXTURE_2D + 5, 1);
  log_error("bind bad target");
  glDeleteTextures(1, &t[2]);
  log_int("IsTexture 0", glIsTexture(0));
  return case_finish();
}
