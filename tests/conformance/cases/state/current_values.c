/* glColor/glNormal in every type convert per table 2.6; glRasterPos-free current state reads. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 8, 8);
  GLfloat f[4];
  glColor4ub(255, 128, 0, 64);
  glGetFloatv(GL_CURRENT_COLOR, f);
  log_floats("glColor4ub(255, 128, 0, 64)", 4, f);
  glColor3b(127, -128, 64);
  glGetFloatv(GL_CURRENT_COLOR, f);
  log_floats("glColor3b(127, -128, 64)", 4, f);
  glColor4us(65535, 32768, 0, 65535);
  glGetFloatv(GL_CURRENT_COLOR, f);
  log_floats("glColor4us", 4, f);
  glColor3i(2147483647, 0, -2147483647 - 1);
  glGetFloatv(GL_CURRENT_COLOR, f);
  log_floats("glColor3i(max, 0, min)", 4, f);
  glColor3d(2, -1, 0.5);
  glGetFloatv(GL_CURRENT_COLOR, f);
  log_floats("glColor3d(2, -1, 0.5): not clamped when current", 4, f);
  glNormal3b(127, 0, -128);
  glGetFloatv(GL_CURRENT_NORMAL, f);
  log_floats("glNormal3b(127, 0, -128)", 3, f);
  glNormal3s(16384, 0, 0);
  glGetFloatv(GL_CURRENT_NORMAL, f);
  log_floats("glNormal3s(16384, 0, 0)", 3, f);
  glTexCoord2i(3, 4);
  glGetFloatv(GL_CURRENT_TEXTURE_COORDS, f);
  log_floats("glTexCoord2i(3, 4)", 4, f);
  glEdgeFlag(GL_FALSE);
  GLboolean e;
  glGetBooleanv(GL_EDGE_FLAG, &e);
  log_int("GL_EDGE_FLAG", e);
  return case_finish();
}
