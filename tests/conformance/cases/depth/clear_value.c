/* glClearDepth(0.5) then GL_LESS: only fragments nearer than the middle of the range pass. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  glMatrixMode(GL_PROJECTION);
  glOrtho(0, 64, 0, 64, -1, 1);
  glClearDepth(0.5);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glBegin(GL_QUADS);
  glColor3f(1, 1, 0);
  glVertex3f(4, 4, 1);
  glVertex3f(60, 4, 1);
  glColor3f(0, 1, 1);
  glVertex3f(60, 60, -1);
  glVertex3f(4, 60, -1);
  glEnd();
  GLfloat v;
  glGetFloatv(GL_DEPTH_CLEAR_VALUE, &v);
  log_float("GL_DEPTH_CLEAR_VALUE", v);
  glClearDepth(7);
  glGetFloatv(GL_DEPTH_CLEAR_VALUE, &v);
  log_float("GL_DEPTH_CLEAR_VALUE after glClearDepth(7): clamped", v);
  return case_finish();
}
