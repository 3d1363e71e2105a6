/* A lit sphere in linear fog, seen in perspective. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 80, 80);
  case_lighting_stage();
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-0.5, 0.5, -0.5, 0.5, 1, 6);
  glMatrixMode(GL_MODELVIEW);
  glTranslatef(0, 0, -3);
  glRotatef(60, 0, 1, 0);
  static const GLfloat white[4] = {1, 1, 1, 1};
  static const GLfloat fogColor[4] = {0.6f, 0.2f, 0.2f, 1};
  glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_FOG);
  glFogi(GL_FOG_MODE, GL_LINEAR);
  glFogf(GL_FOG_START, 2.2f);
  glFogf(GL_FOG_END, 3.8f);
  glFogfv(GL_FOG_COLOR, fogColor);
  case_sphere(24, 16);
  return case_finish();
}
