/* Zero-length lines, zero-area triangles and collinear quads produce no (or only point-like)
 * pixels. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  glColor3f(1, 1, 1);
  glBegin(GL_LINES);
  glVertex2f(10.5f, 10.5f);
  glVertex2f(10.5f, 10.5f);
  glEnd();
  glBegin(GL_TRIANGLES);
  glVertex2f(20, 20);
  glVertex2f(40, 40);
  glVertex2f(60, 60); /* collinear */
  glVertex2f(30.5f, 50.5f);
  glVertex2f(30.5f, 50.5f);
  glVertex2f(30.5f, 50.5f);
  glEnd();
  glBegin(GL_QUADS);
  glVertex2f(4, 60);
  glVertex2f(30, 60);
  glVertex2f(50, 60);
  glVertex2f(60, 60);
  glEnd();
  glColor3f(0, 1, 0); /* a visible reference */
  glBegin(GL_POINTS);
  glVertex2f(3.5f, 3.5f);
  glEnd();
  return case_finish();
}
