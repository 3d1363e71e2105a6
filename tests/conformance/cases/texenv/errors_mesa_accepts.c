/* Texture environment, texgen and unit calls that GL 1.5 rejects and Mesa (a GL 3.3 context
 * with more extensions) accepts: GL_ONE as a combine source (GL 1.5 table 3.23 lists
 * TEXTURE, TEXTUREn, CONSTANT, PRIMARY_COLOR, PREVIOUS), the scalar glTexEnvi/glTexGenf with
 * vector pnames (3.8.13, 2.11.4), a unit beyond GL_MAX_TEXTURE_UNITS in glActiveTexture and
 * glMultiTexCoord, and a non-unit target in glMultiTexCoord (2.7, 2.5: GL_INVALID_ENUM). */
#include <GL/gl.h>
#include <GL/glext.h>

#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 8, 8);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
  glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_ONE);
  log_error("SOURCE0_RGB GL_ONE");
  GLint v;
  glGetTexEnviv(GL_TEXTURE_ENV, GL_SOURCE0_RGB, &v);
  log_int("GL_SOURCE0_RGB", v);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, 1);
  log_error("glTexEnvi of ENV_COLOR");
  GLfloat plane[4] = {2, 2, 2, 2};
  glTexGenf(GL_S, GL_OBJECT_PLANE, 1.0f);
  log_error("glTexGenf(GL_OBJECT_PLANE)");
  glGetTexGenfv(GL_S, GL_OBJECT_PLANE, plane);
  log_float("S object plane x", plane[0]);
  glActiveTexture(GL_TEXTURE0 + 31);
  log_error("glActiveTexture(GL_TEXTURE31)");
  glActiveTexture(GL_TEXTURE0);
  glMultiTexCoord2f(GL_TEXTURE0 + 31, 1, 1);
  log_error("glMultiTexCoord2f(GL_TEXTURE31)");
  glMultiTexCoord2f(GL_TEXTURE_2D, 1, 1);
  log_error("glMultiTexCoord2f(GL_TEXTURE_2D)");
  return case_finish();
}
