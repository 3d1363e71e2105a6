/* Near and far plane clipping of a perspective-viewed tilted quad with colour along depth. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-1, 1, -1, 1, 1, 3);
  glMatrixMode(GL_MODELVIEW);
  glBegin(GL_QUADS);
  glColor3f(1, 0, 0);
  glVertex3f(-0.8f, -0.9f, -0.5f);
  glColor3f(1, 0, 0);
  glVertex3f(0.8f, -0.9f, -0.5f);
  glColor3f(0, 0, 1);
  glVertex3f(2.5f, 0.9f, -5);
  glColor3f(0, 0, 1);
  glVertex3f(-2.5f, 0.9f, -5);
  glEnd();
  return case_finish();
}
