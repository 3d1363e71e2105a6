/* GL_LINE_SMOOTH with blending: a fan of lines of widths 1 to 4. */
#include <math.h>
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 96, 96);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_LINE_SMOOTH);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  for (int i = 0; i < 12; ++i) {
    const double a = (double)i * 3.14159265358979 / 12.0;
    glLineWidth(1.0f + (float)(i % 4));
    glBegin(GL_LINES);
    glColor3f(1, 1, 1);
    glVertex2f(48, 48);
    glColor3f(0.3f, 0.7f, 1);
    glVertex2f(48 + 44 * (float)cos(a), 48 + 44 * (float)sin(a));
    glEnd();
  }
  GLboolean on;
  glGetBooleanv(GL_LINE_SMOOTH, &on);
  log_int("GL_LINE_SMOOTH", on);
  return case_finish();
}
