/* A wide line strip (width 5) with sharp turns: each segment is its own parallelogram. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  glLineWidth(5);
  glBegin(GL_LINE_STRIP);
  for (int i = 0; i < 7; ++i) {
    glColor3f((float)(i & 1), 0.5f, 1.0f - (float)(i & 1));
    glVertex2f(6.0f + (float)i * 9, (i & 1) ? 56.0f : 8.0f);
  }
  glEnd();
  return case_finish();
}
