/* Lists calling lists, matrix changes inside lists, and the GL_MAX_LIST_NESTING limit (64). */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 136, 32);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  GLuint base = glGenLists(70);
  glNewList(base, GL_COMPILE); /* a unit square */
  glRectf(0, 0, 1, 1);
  glEndList();
  for (GLuint i = 1; i < 70; ++i) { /* list i: a square, move right, call list i - 1 */
    glNewList(base + i, GL_COMPILE);
    glRectf(0, 0, 1, 1);
    glTranslatef(1.9f, 0, 0);
    glCallList(base + i - 1);
    glEndList();
  }
  GLint n;
  glGetIntegerv(GL_MAX_LIST_NESTING, &n);
  log_int("GL_MAX_LIST_NESTING", n);
  glColor3f(0, 1, 0);
  glTranslatef(0, 4, 0);
  glScalef(1, 8, 1);
  glPushMatrix();
  glCallList(base + 50); /* depth 51: all 51 squares */
  glPopMatrix();
  glColor3f(1, 0, 0);
  glTranslatef(0, 1.5f, 0);
  glCallList(base + 69); /* depth 70: the 6 calls past depth 64 are ignored */
  log_error("after the deep call");
  return case_finish();
}
