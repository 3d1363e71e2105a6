/* GL_LINES in all octants, flat (left: the second vertex's colour) and smooth (right). */
#include <math.h>
#include "case.h"

static void draw(void) {
  glBegin(GL_LINES);
  for (int i = 0; i < 16; ++i) {
    float a = (float)i * 0.3926991f;
    glColor3f(1, 1, 1);
    glVertex2f(32.0f + 4.0f * cosf(a), 32.0f + 4.0f * sinf(a));
    glColor3f((float)(i & 1), (float)(i & 2) / 2, (float)(i & 4) / 4);
    glVertex2f(32.0f + 29.0f * cosf(a), 32.0f + 29.0f * sinf(a));
  }
  glEnd();
}

int main(int argc, char** argv) {
  case_init(argc, argv, 128, 64);
  case_flat_and_smooth(draw);
  return case_finish();
}
