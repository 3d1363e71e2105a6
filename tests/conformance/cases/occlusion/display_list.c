/* glBeginQuery and glEndQuery compiled into a display list act when the list is called. */
#define GL_GLEXT_PROTOTYPES
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  GLuint q;
  glGenQueries(1, &q);
  GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glBeginQuery(GL_SAMPLES_PASSED, q);
  glColor3f(0.4f, 0.9f, 0.2f);
  glRectf(8, 8, 24, 40);
  glEndQuery(GL_SAMPLES_PASSED);
  glEndList();
  log_error("compiling");
  log_int("glIsQuery before the list ran", glIsQuery(q));
  GLint cur = -1;
  glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, &cur);
  log_int("GL_CURRENT_QUERY after compiling", cur);
  glCallList(list);
  GLint n = -1;
  glGetQueryObjectiv(q, GL_QUERY_RESULT, &n);
  log_int("samples of the list's rectangle", n);
  glDeleteLists(list, 1);
  glDeleteQueries(1, &q);
  return case_finish();
}
