/* glDeleteLists, calling a deleted list (a no-op), and the list errors of GL 1.5 section 5.4. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  GLuint l = glGenLists(3);
  for (GLuint i = 0; i < 3; ++i) {
    glNewList(l + i, GL_COMPILE);
    glColor3f(1, (float)i / 2.0f, 0);
    glRectf(4.0f + (float)i * 20, 4, 20.0f + (float)i * 20, 60);
    glEndList();
  }
  glDeleteLists(l + 1, 1);
  for (GLuint i = 0; i < 3; ++i) glCallList(l + i);
  log_int("glIsList(deleted)", glIsList(l + 1));
  glNewList(0, GL_COMPILE);
  log_error("glNewList(0)");
  glNewList(l, GL_COMPILE + 7);
  log_error("glNewList(bad mode)");
  glEndList();
  log_error("glEndList without glNewList");
  glNewList(l + 1, GL_COMPILE);
  glNewList(l + 2, GL_COMPILE);
  log_error("glNewList inside glNewList");
  glEndList();
  glDeleteLists(l, -1);
  log_error("glDeleteLists(range -1)");
  log_int("glGenLists(0)", (GLint)glGenLists(0));
  return case_finish();
}
