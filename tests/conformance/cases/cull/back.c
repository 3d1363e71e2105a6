/* Culling GL_BACK with both windings, then glFrontFace(GL_CW) flips which survive. */
#include "case.h"

static void pair(float x) {
  glBegin(GL_TRIANGLES);
  glColor3f(0, 1, 0); /* counter-clockwise */
  glVertex2f(x + 2, 4);
  glVertex2f(x + 28, 4);
  glVertex2f(x + 15, 28);
  glColor3f(1, 0, 0); /* clockwise */
  glVertex2f(x + 2, 36);
  glVertex2f(x + 15, 60);
  glVertex2f(x + 28, 36);
  glEnd();
}

int main(int argc, char** argv) {
  case_init(argc, argv, 96, 64);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  pair(0);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  pair(32);
  glFrontFace(GL_CW);
  pair(64);
  GLint v;
  glGetIntegerv(GL_FRONT_FACE, &v);
  log_int("GL_FRONT_FACE", v);
  glGetIntegerv(GL_CULL_FACE_MODE, &v);
  log_int("GL_CULL_FACE_MODE", v);
  log_int("glIsEnabled(GL_CULL_FACE)", glIsEnabled(GL_CULL_FACE));
  return case_finish();
}
