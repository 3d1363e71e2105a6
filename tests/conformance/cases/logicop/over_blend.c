/* The logic op wins over blending when both are enabled (GL 1.5 4.1.8); GL_XOR drawn
 * twice restores the destination. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_pixel_projection();
  glClearColor(0.2f, 0.4f, 0.6f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_BLEND);
  glBlendFunc(GL_ZERO, GL_ONE);
  glEnable(GL_COLOR_LOGIC_OP);
  glLogicOp(GL_XOR);
  glColor3f(1, 1, 1);
  glRectf(4, 4, 40, 40);
  glRectf(24, 24, 60, 60);
  glDisable(GL_COLOR_LOGIC_OP);
  glColor3f(1, 0, 0);
  glRectf(0, 50, 10, 60); /* blending alone: ZERO, ONE keeps the destination */
  GLubyte px[12];
  glReadPixels(10, 10, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
  glReadPixels(30, 30, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px + 4);
  glReadPixels(5, 55, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px + 8);
  log_bytes("xor once, twice, blend only", 12, px);
  return case_finish();
}
