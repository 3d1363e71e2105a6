/* All sixteen logic ops (4 x 4 grid) with GL_COLOR_LOGIC_OP over a two-colour background;
 * pixel values read back. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 128, 128);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  glColor4ub(0x5A, 0xC3, 0x0F, 0xF0);
  glRectf(0, 0, 128, 64);
  glColor4ub(0xA5, 0x3C, 0xF0, 0x0F);
  glRectf(0, 64, 128, 128);
  glEnable(GL_COLOR_LOGIC_OP);
  for (int op = 0; op < 16; ++op) {
    glLogicOp(GL_CLEAR + (GLenum)op);
    const float x = (float)(op % 4) * 32, y = (float)(op / 4) * 32;
    glColor4ub(0x33, 0x66, 0xCC, 0x99);
    glRectf(x + 4, y + 4, x + 28, y + 28);
  }
  GLubyte px[16 * 4];
  for (int op = 0; op < 16; ++op)
    glReadPixels((op % 4) * 32 + 16, (op / 4) * 32 + 16, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE,
                 px + op * 4);
  for (int op = 0; op < 16; ++op) log_bytes("op pixel", 4, px + op * 4);
  GLint v;
  glGetIntegerv(GL_LOGIC_OP_MODE, &v);
  log_int("GL_LOGIC_OP_MODE", v);
  GLboolean on;
  glGetBooleanv(GL_COLOR_LOGIC_OP, &on);
  log_int("GL_COLOR_LOGIC_OP", on);
  glLogicOp(GL_ONE);
  log_error("glLogicOp(GL_ONE)");
  return case_finish();
}
