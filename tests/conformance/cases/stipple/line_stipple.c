/* glLineStipple patterns and repeat factors 1, 2 and 5 on horizontal and diagonal lines. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_LINE_STIPPLE);
  static const GLushort pat[4] = {0x00FF, 0x0F0F, 0xAAAA, 0x1C47};
  for (int i = 0; i < 12; ++i) {
    glLineStipple(i % 3 == 2 ? 5 : i % 3 + 1, pat[i / 3]);
    glColor3f(1, (float)(i % 3) / 2.0f, (float)(i / 3) / 3.0f);
    glBegin(GL_LINES);
    glVertex2f(2, 4.5f + (float)i * 5);
    glVertex2f(62, 4.5f + (float)i * 5 + (float)(i & 1) * 3);
    glEnd();
  }
  GLint v;
  glGetIntegerv(GL_LINE_STIPPLE_PATTERN, &v);
  log_int("GL_LINE_STIPPLE_PATTERN", v);
  glGetIntegerv(GL_LINE_STIPPLE_REPEAT, &v);
  log_int("GL_LINE_STIPPLE_REPEAT", v);
  return case_finish();
}
