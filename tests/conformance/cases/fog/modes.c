/* GL_LINEAR, GL_EXP and GL_EXP2 fog (columns) over a quad going from near to far, with
 * the fog parameters read back. */
#include "case.h"

int main(int argc, char** argv) {
  static const GLenum modes[3] = {GL_LINEAR, GL_EXP, GL_EXP2};
  case_init(argc, argv, 96, 64);
  glMatrixMode(GL_PROJECTION);
  glFrustum(-1, 1, -1, 1, 1, 10);
  glMatrixMode(GL_MODELVIEW);
  glClearColor(0.1f, 0.1f, 0.1f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  static const GLfloat fogColor[4] = {0.7f, 0.75f, 0.8f, 1};
  glEnable(GL_FOG);
  glFogfv(GL_FOG_COLOR, fogColor);
  glFogf(GL_FOG_START, 1.5f);
  glFogf(GL_FOG_END, 8);
  glFogf(GL_FOG_DENSITY, 0.35f);
  for (int m = 0; m < 3; ++m) {
    glFogi(GL_FOG_MODE, (GLint)modes[m]);
    const float x0 = -1 + (float)m * 2.0f / 3, x1 = x0 + 0.6f;
    glBegin(GL_QUADS);
    glColor3f(1, 0.3f, 0);
    glVertex3f(x0 * 1.2f, -1.1f, -1.2f);
    glVertex3f(x1 * 1.2f, -1.1f, -1.2f);
    glColor3f(0, 0.4f, 1);
    glVertex3f(x1 * 9, 9, -9.5f);
    glVertex3f(x0 * 9, 9, -9.5f);
    glEnd();
  }
  GLint mode;
  GLfloat v[4];
  glGetIntegerv(GL_FOG_MODE, &mode);
  log_int("GL_FOG_MODE", mode);
  glGetFloatv(GL_FOG_START, v);
  glGetFloatv(GL_FOG_END, v + 1);
  glGetFloatv(GL_FOG_DENSITY, v + 2);
  log_floats("GL_FOG_START/END/DENSITY", 3, v);
  glGetFloatv(GL_FOG_COLOR, v);
  log_floats("GL_FOG_COLOR", 4, v);
  glFogf(GL_FOG_DENSITY, -1);
  log_error("glFogf(GL_FOG_DENSITY, -1)");
  glFogi(GL_FOG_MODE, GL_LINE);
  log_error("glFogi(GL_FOG_MODE, GL_LINE)");
  glFogf(GL_FOG_COLOR, 1);
  log_error("glFogf(GL_FOG_COLOR, 1)");
  return case_finish();
}
