/* Vertices given directly with w = 0 and w < 0 through glVertex4f: clipped in homogeneous space. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  glClear(GL_COLOR_BUFFER_BIT);
  glBegin(GL_TRIANGLES);
  glColor3f(1, 0.5f, 0);
  glVertex4f(-0.8f, -0.8f, 0, 1);
  glVertex4f(0.8f, -0.8f, 0, 1);
  glVertex4f(0, 1, 0, 0); /* a point at infinity */
  glColor3f(0, 0.5f, 1);
  glVertex4f(-0.5f, 0.2f, 0, 1);
  glVertex4f(0.5f, 0.2f, 0, 1);
  glVertex4f(0.2f, 0.5f, 0, -1); /* w < 0: maps to the opposite side */
  glEnd();
  return case_finish();
}
