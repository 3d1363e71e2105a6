/* GL_FOG_BIT and GL_COLOR_BUFFER_BIT push/pop of fog, alpha test, blend and logic op state,
 * and display-list compilation of those calls. */
#include "case.h"

static void logState(const char* what) {
  GLint i[6];
  GLfloat f[3];
  glGetIntegerv(GL_FOG_MODE, &i[0]);
  glGetIntegerv(GL_ALPHA_TEST_FUNC, &i[1]);
  glGetIntegerv(GL_BLEND_SRC, &i[2]);
  glGetIntegerv(GL_BLEND_DST, &i[3]);
  glGetIntegerv(GL_LOGIC_OP_MODE, &i[4]);
  i[5] = glIsEnabled(GL_FOG) * 1 + glIsEnabled(GL_BLEND) * 2 + glIsEnabled(GL_ALPHA_TEST) * 4 +
         glIsEnabled(GL_COLOR_LOGIC_OP) * 8;
  glGetFloatv(GL_FOG_DENSITY, &f[0]);
  glGetFloatv(GL_FOG_START, &f[1]);
  glGetFloatv(GL_ALPHA_TEST_REF, &f[2]);
  log_str("state", what);
  log_ints("  fog mode, alpha func, blend src/dst, logic op, enables", 6, i);
  log_floats("  density, start, alpha ref", 3, f);
}

int main(int argc, char** argv) {
  case_init(argc, argv, 8, 8);
  logState("defaults");
  glPushAttrib(GL_FOG_BIT | GL_COLOR_BUFFER_BIT);
  GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glFogi(GL_FOG_MODE, GL_LINEAR);
  glFogf(GL_FOG_DENSITY, 0.5f);
  glFogf(GL_FOG_START, 2);
  glAlphaFunc(GL_GREATER, 0.25f);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE);
  glLogicOp(GL_XOR);
  glEnable(GL_FOG);
  glEnable(GL_BLEND);
  glEnable(GL_ALPHA_TEST);
  glEnable(GL_COLOR_LOGIC_OP);
  glEndList();
  logState("after compiling");
  glCallList(list);
  logState("after calling");
  glPopAttrib();
  logState("popped");
  return case_finish();
}
