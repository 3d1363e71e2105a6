/* GL_TRIANGLES, flat (left: the third vertex's colour, spec 2.13.7) and smooth (right). */
#include "case.h"

static void draw(void) {
  glBegin(GL_TRIANGLES);
  glColor3f(1, 0, 0);
  glVertex2f(4, 4);
  glColor3f(0, 1, 0);
  glVertex2f(60, 10);
  glColor3f(0, 0, 1);
  glVertex2f(20, 60);
  glColor3f(1, 1, 0);
  glVertex2f(60, 20);
  glColor3f(0, 1, 1);
  glVertex2f(62, 62);
  glColor3f(1, 0, 1);
  glVertex2f(30, 62);
  glEnd();
}

int main(int argc, char** argv) {
  case_init(argc, argv, 128, 64);
  case_flat_and_smooth(draw);
  return case_finish();
}
