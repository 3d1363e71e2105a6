/* glTexGen errors (GL 1.5 2.11.4): bad coordinate, bad pname, bad mode, SPHERE_MAP on R or Q,
 * vector pnames through the scalar call, inside glBegin; and the queries' errors. */

#include "gen_util.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 8, 8);
  glTexGeni(GL_S + 4, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
  log_error("coord GL_Q + 1");
  glTexGeni(GL_S, GL_TEXTURE_ENV_MODE, GL_OBJECT_LINEAR);
  log_error("pname GL_TEXTURE_ENV_MODE");
  glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_LINEAR);
  log_error("mode GL_LINEAR");
  glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
  log_error("R SPHERE_MAP");
  glTexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
  log_error("Q SPHERE_MAP");
  glTexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
  log_error("Q REFLECTION_MAP");
  glTexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GL_NORMAL_MAP);
  log_error("Q NORMAL_MAP");
  glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
  log_error("R REFLECTION_MAP");
  const GLint p[4] = {1, 2, 3, 4};
  glTexGeniv(GL_T, GL_EYE_PLANE, p);
  log_error("glTexGeniv(GL_EYE_PLANE)");
  const GLdouble d[4] = {0.5, 0.25, 0.125, 2};
  glTexGendv(GL_R, GL_OBJECT_PLANE, d);
  log_error("glTexGendv(GL_OBJECT_PLANE)");
  GLint iv[4];
  GLdouble dv[4];
  glGetTexGeniv(GL_T, GL_EYE_PLANE, iv);
  log_ints("T eye plane as integers", 4, iv);
  glGetTexGendv(GL_R, GL_OBJECT_PLANE, dv);
  log_doubles("R object plane as doubles", 4, dv);
  glGetTexGeniv(GL_S + 7, GL_TEXTURE_GEN_MODE, iv);
  log_error("glGetTexGen bad coord");
  glGetTexGeniv(GL_S, GL_TEXTURE_ENV_COLOR, iv);
  log_error("glGetTexGen bad pname");
  glBegin(GL_POINTS);
  glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
  glEnd();
  log_error("glTexGen inside glBegin");
  GLint m[4];
  for (int c = 0; c < 4; ++c) glGetTexGeniv(GL_S + (GLenum)c, GL_TEXTURE_GEN_MODE, &m[c]);
  log_ints("S, T, R, Q modes", 4, m);
  glEnable(GL_TEXTURE_GEN_Q + 1);
  log_error("glEnable(GL_TEXTURE_GEN_Q + 1)");
  return case_finish();
}
