/* Logic ops on the 5/6/5-bit channels of an RGB 565 buffer. */
#include "case.h"

int main(int argc, char** argv) {
  case_init_ext(argc, argv, 64, 32, OSMESA_RGB_565, GL_UNSIGNED_SHORT_5_6_5, 0, 0, 0);
  case_pixel_projection();
  glClearColor(0.25f, 0.5f, 0.75f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_COLOR_LOGIC_OP);
  static const GLenum ops[4] = {GL_XOR, GL_INVERT, GL_AND_REVERSE, GL_OR_INVERTED};
  for (int i = 0; i < 4; ++i) {
    glLogicOp(ops[i]);
    glColor3f(0.6f, 0.3f, 0.9f);
    glRectf((float)i * 16 + 2, 2, (float)i * 16 + 14, 30);
  }
  return case_finish();
}
