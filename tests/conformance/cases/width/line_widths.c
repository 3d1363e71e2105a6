/* Aliased wide lines of widths 1 to 6, x-major and y-major (drawn as spans of `width` pixels). */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 128, 64);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  for (int i = 0; i < 6; ++i) {
    glLineWidth((float)(i + 1));
    glColor3f(1, (float)i / 5.0f, 0.2f);
    glBegin(GL_LINES);
    glVertex2f(2, 4.0f + (float)i * 10);
    glVertex2f(56, 8.0f + (float)i * 10);
    glVertex2f(66.0f + (float)i * 10, 2);
    glVertex2f(70.0f + (float)i * 10, 62);
    glEnd();
  }
  GLfloat r[2];
  glGetFloatv(GL_ALIASED_LINE_WIDTH_RANGE, r);
  log_float("GL_ALIASED_LINE_WIDTH_RANGE min", r[0]);
  glLineWidth(0);
  log_error("glLineWidth(0)");
  return case_finish();
}
