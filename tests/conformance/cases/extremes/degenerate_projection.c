/* Degenerate projections: an all-zero matrix and w = 0 everywhere draw nothing; a matrix that
 * flattens y collapses the triangle to nothing and the line onto the middle row.
 */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  glClear(GL_COLOR_BUFFER_BIT);
  static const GLfloat zero[16] = {0};
  static const GLfloat w0[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0};
  static const GLfloat flat[16] = {1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  const GLfloat* ms[3] = {zero, w0, flat};
  glMatrixMode(GL_PROJECTION);
  for (int i = 0; i < 3; ++i) {
    glLoadMatrixf(ms[i]);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0);
    glVertex2f(-0.8f, -0.8f);
    glVertex2f(0.8f, -0.8f);
    glVertex2f(0, 0.8f);
    glEnd();
    glBegin(GL_LINES);
    glVertex2f(-1, 0.5f);
    glVertex2f(1, 0.5f);
    glEnd();
    log_error("after drawing");
  }
  glLoadIdentity();
  glFrustum(1, 1, -1, 1, 1, 2);
  log_error("glFrustum(left == right)");
  glColor3f(0, 1, 0);
  glRectf(-0.5f, -0.5f, 0.5f, 0.5f); /* identity still: a visible square */
  return case_finish();
}
