/* The scissor box clips both drawing and glClear. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_pixel_projection();
  glClearColor(0.2f, 0.2f, 0.2f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_SCISSOR_TEST);
  glScissor(8, 8, 40, 24);
  glClearColor(0, 0, 0.6f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glScissor(20, 4, 30, 50);
  glBegin(GL_TRIANGLES);
  glColor3f(1, 1, 0);
  glVertex2f(0, 0);
  glVertex2f(64, 10);
  glVertex2f(30, 64);
  glEnd();
  GLint box[4];
  glGetIntegerv(GL_SCISSOR_BOX, box);
  log_ints("GL_SCISSOR_BOX", 4, box);
  glScissor(0, 0, -1, 4);
  log_error("glScissor(width -1)");
  glGetIntegerv(GL_SCISSOR_BOX, box);
  log_ints("GL_SCISSOR_BOX after the error", 4, box);
  return case_finish();
}
