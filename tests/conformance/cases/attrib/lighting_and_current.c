/* glPopAttrib restores a material (GL_LIGHTING_BIT), a light's enable (GL_ENABLE_BIT) and the
 * current colour under GL_ALL_ATTRIB_BITS (GL 1.5 §6.1.14 and table 6.x), each in isolation. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 8, 8);
  GLfloat f[4];
  glPushAttrib(GL_LIGHTING_BIT);
  glMaterialf(GL_FRONT, GL_SHININESS, 20);
  glPopAttrib();
  glGetMaterialfv(GL_FRONT, GL_SHININESS, f);
  log_float("GL_LIGHTING_BIT: front shininess", f[0]);

  glPushAttrib(GL_ENABLE_BIT);
  glEnable(GL_LIGHT3);
  glPopAttrib();
  log_int("GL_ENABLE_BIT: light 3", glIsEnabled(GL_LIGHT3));

  glPushAttrib(GL_LIGHTING_BIT);
  glEnable(GL_LIGHT5);
  glPopAttrib();
  log_int("GL_LIGHTING_BIT: light 5", glIsEnabled(GL_LIGHT5));

  glPushAttrib(GL_ALL_ATTRIB_BITS);
  glColor3f(0, 1, 0);
  glPopAttrib();
  glGetFloatv(GL_CURRENT_COLOR, f);
  log_floats("GL_ALL_ATTRIB_BITS: current colour", 4, f);

  glPushAttrib(GL_CURRENT_BIT);
  glColor3f(0, 0, 1);
  glPopAttrib();
  glGetFloatv(GL_CURRENT_COLOR, f);
  log_floats("GL_CURRENT_BIT: current colour", 4, f);
  log_error("after the pops");
  return case_finish();
}
