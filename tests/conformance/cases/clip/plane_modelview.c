/* A clip plane is transformed by the inverse modelview current when it is specified. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_unit_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  GLdouble eq[4] = {0, -1, 0, 0};
  glPushMatrix();
  glRotatef(45, 0, 0, 1);
  glClipPlane(GL_CLIP_PLANE0, eq);
  glPopMatrix();
  glEnable(GL_CLIP_PLANE0);
  glBegin(GL_TRIANGLES);
  glColor3f(1, 0, 0);
  glVertex2f(-1, -1);
  glColor3f(0, 1, 0);
  glVertex2f(1, -1);
  glColor3f(0, 0, 1);
  glVertex2f(0, 1);
  glEnd();
  GLdouble got[4];
  glGetClipPlane(GL_CLIP_PLANE0, got);
  log_doubles("GL_CLIP_PLANE0 (eye coordinates)", 4, got);
  return case_finish();
}
