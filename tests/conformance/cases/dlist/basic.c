/* glNewList(GL_COMPILE) records without drawing; glCallList replays with the current matrix. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  GLuint l = glGenLists(1);
  glNewList(l, GL_COMPILE);
  glBegin(GL_TRIANGLES);
  glColor3f(1, 0, 0);
  glVertex2f(0, 0);
  glColor3f(0, 1, 0);
  glVertex2f(20, 0);
  glColor3f(0, 0, 1);
  glVertex2f(10, 18);
  glEnd();
  glEndList();
  glFinish();
  GLubyte px[4];
  glReadPixels(10, 5, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
  log_bytes("pixel after GL_COMPILE (still clear)", 4, px);
  for (int i = 0; i < 3; ++i) {
    glLoadIdentity();
    glTranslatef(4.0f + (float)i * 20, 4.0f + (float)i * 20, 0);
    glCallList(l);
  }
  log_int("glIsList(l)", glIsList(l));
  log_int("glIsList(l + 1)", glIsList(l + 1));
  GLint mode;
  glGetIntegerv(GL_LIST_MODE, &mode);
  log_int("GL_LIST_MODE outside a list", mode);
  return case_finish();
}
