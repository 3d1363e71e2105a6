/* GL_COMPILE_AND_EXECUTE draws while recording; glGet inside a list executes immediately. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  GLuint l = glGenLists(1);
  glNewList(l, GL_COMPILE_AND_EXECUTE);
  glColor3f(1, 0.5f, 0);
  glRectf(4, 4, 28, 28);
  GLint mode, index;
  glGetIntegerv(GL_LIST_MODE, &mode);
  glGetIntegerv(GL_LIST_INDEX, &index);
  glEndList();
  log_int("GL_LIST_MODE inside", mode);
  log_int("GL_LIST_INDEX inside is l", index == (GLint)l);
  glTranslatef(32, 32, 0);
  glCallList(l);
  return case_finish();
}
