/* glPushAttrib(GL_TEXTURE_BIT) saves the bindings and the bound objects' parameters,
 * GL_ENABLE_BIT the target enables (GL 1.5 6.1.14, tables 6.19-6.20). */

#include "tex_util.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 16, 16);
  GLuint t[2];
  glGenTextures(2, t);
  glBindTexture(GL_TEXTURE_2D, t[0]);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glEnable(GL_TEXTURE_2D);
  glPushAttrib(GL_TEXTURE_BIT | GL_ENABLE_BIT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP);
  glBindTexture(GL_TEXTURE_2D, t[1]);
  glDisable(GL_TEXTURE_2D);
  glEnable(GL_TEXTURE_1D);
  glPopAttrib();
  GLint v[5];
  glGetIntegerv(GL_TEXTURE_BINDING_2D, &v[0]);
  v[0] = (GLuint)v[0] == t[0];
  glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, &v[1]);
  glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, &v[2]);
  v[3] = glIsEnabled(GL_TEXTURE_2D);
  v[4] = glIsEnabled(GL_TEXTURE_1D);
  log_ints("binding restored, min filter, wrap s, 2D on, 1D on", 5, v);
  glPushAttrib(GL_ENABLE_BIT);
  glDisable(GL_TEXTURE_2D);
  glPopAttrib();
  log_int("2D after ENABLE_BIT pop", glIsEnabled(GL_TEXTURE_2D));
  log_error("after the stack");
  return case_finish();
}
