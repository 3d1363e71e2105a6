/* The stipple counter continues across a strip's segments and restarts for each GL_LINES pair. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_LINE_STIPPLE);
  glLineStipple(2, 0x3F07);
  glColor3f(1, 1, 1);
  glBegin(GL_LINE_STRIP);
  for (int i = 0; i < 8; ++i) glVertex2f(2.0f + (float)i * 8, (i & 1) ? 28.0f : 6.0f);
  glEnd();
  glColor3f(0, 1, 0);
  glBegin(GL_LINES);
  for (int i = 0; i < 7; ++i) {
    glVertex2f(2.0f + (float)i * 8, (i & 1) ? 58.0f : 36.0f);
    glVertex2f(10.0f + (float)i * 8, (i & 1) ? 36.0f : 58.0f);
  }
  glEnd();
  return case_finish();
}
