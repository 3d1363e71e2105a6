/* Triangles and lines with a vertex behind the eye (w < 0) are clipped at the near plane. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glFrustum(-0.1, 0.1, -0.1, 0.1, 0.1, 10);
  glMatrixMode(GL_MODELVIEW);
  glBegin(GL_TRIANGLES);
  glColor3f(1, 0, 0);
  glVertex3f(-1, -0.5f, -2);
  glColor3f(0, 1, 0);
  glVertex3f(1, -0.5f, -2);
  glColor3f(0, 0, 1);
  glVertex3f(0, -0.5f, 3); /* behind the eye */
  glEnd();
  glBegin(GL_LINES);
  glColor3f(1, 1, 1);
  glVertex3f(-0.5f, 0.3f, -1);
  glColor3f(1, 1, 0);
  glVertex3f(0.5f, 0.3f, 1); /* behind */
  glEnd();
  glBegin(GL_TRIANGLES); /* all three behind: nothing */
  glColor3f(1, 0, 1);
  glVertex3f(-1, 0, 1);
  glVertex3f(1, 0, 1);
  glVertex3f(0, 1, 1);
  glEnd();
  return case_finish();
}
