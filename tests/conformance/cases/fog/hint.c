/* GL_FOG_HINT GL_FASTEST (left) and GL_NICEST (right) with GL_EXP2 fog on large
 * triangles, where per-vertex and per-pixel evaluation may differ. */
#include "case.h"

static void scene(float x) {
  glBegin(GL_TRIANGLES);
  glColor3f(1, 0.8f, 0.2f);
  glVertex3f(x - 0.9f, -1, -1.1f);
  glVertex3f(x + 0.9f, -1, -1.1f);
  glColor3f(0.2f, 0.8f, 1);
  glVertex3f(x * 6, 7, -8);
  glEnd();
}

int main(int argc, char** argv) {
  case_init(argc, argv, 96, 64);
  glMatrixMode(GL_PROJECTION);
  glFrustum(-1, 1, -1, 1, 1, 10);
  glMatrixMode(GL_MODELVIEW);
  glClear(GL_COLOR_BUFFER_BIT);
  static const GLfloat fogColor[4] = {0.5f, 0.5f, 0.5f, 1};
  glEnable(GL_FOG);
  glFogfv(GL_FOG_COLOR, fogColor);
  glFogi(GL_FOG_MODE, GL_EXP2);
  glFogf(GL_FOG_DENSITY, 0.25f);
  glHint(GL_FOG_HINT, GL_FASTEST);
  scene(-0.5f);
  glHint(GL_FOG_HINT, GL_NICEST);
  scene(0.5f);
  GLint h;
  glGetIntegerv(GL_FOG_HINT, &h);
  log_int("GL_FOG_HINT", h);
  return case_finish();
}
