/* A viewport far larger than the window and offset off-screen: only the visible part is drawn. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  glClear(GL_COLOR_BUFFER_BIT);
  glViewport(-2000, -1000, 4096, 4096);
  glBegin(GL_TRIANGLES);
  glColor3f(1, 0, 0);
  glVertex2f(-0.016f, -0.506f); /* window (30, 30) is NDC (-0.0088, -0.497) here */
  glColor3f(0, 1, 0);
  glVertex2f(0.0f, -0.5f);
  glColor3f(0, 0, 1);
  glVertex2f(-0.01f, -0.488f);
  glEnd();
  glViewport(40, 40, 100, 100);
  glColor3f(1, 1, 0);
  glRectf(-1, -1, 1, 1);
  return case_finish();
}
