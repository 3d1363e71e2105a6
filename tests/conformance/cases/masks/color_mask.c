/* glColorMask per channel: four quads each writing only some of R, G, B, A over a grey clear. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_pixel_projection();
  glClearColor(0.5f, 0.5f, 0.5f, 0.5f);
  glClear(GL_COLOR_BUFFER_BIT);
  static const GLboolean m[4][4] = {{1, 0, 0, 1}, {0, 1, 0, 0}, {0, 0, 1, 1}, {1, 1, 0, 0}};
  for (int i = 0; i < 4; ++i) {
    glColorMask(m[i][0], m[i][1], m[i][2], m[i][3]);
    glColor4f(1, 1, 1, 1);
    glRectf((float)(i % 2) * 32 + 2, (float)(i / 2) * 32 + 2, (float)(i % 2) * 32 + 30,
            (float)(i / 2) * 32 + 30);
  }
  GLboolean got[4];
  glGetBooleanv(GL_COLOR_WRITEMASK, got);
  log_ints("GL_COLOR_WRITEMASK", 4, (GLint[4]){got[0], got[1], got[2], got[3]});
  return case_finish();
}
