/* glClearColor + glClear: the whole buffer takes the clear colour, queries read it back. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  glClearColor(0.25f, 0.5f, 0.75f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  log_error("after glClear");
  GLfloat c[4];
  glGetFloatv(GL_COLOR_CLEAR_VALUE, c);
  log_floats("GL_COLOR_CLEAR_VALUE", 4, c);
  return case_finish();
}
