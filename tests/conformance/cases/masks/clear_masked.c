/* glClear honours glColorMask and the scissor box together. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  glClearColor(0.2f, 0.2f, 0.8f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE);
  glClearColor(1, 1, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT); /* red goes to 1, green stays */
  glEnable(GL_SCISSOR_TEST);
  glScissor(16, 16, 32, 32);
  glColorMask(GL_FALSE, GL_TRUE, GL_FALSE, GL_FALSE);
  glClear(GL_COLOR_BUFFER_BIT); /* green to 1 inside the box */
  return case_finish();
}
