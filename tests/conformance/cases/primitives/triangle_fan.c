/* GL_TRIANGLE_FAN around a centre vertex; flat takes vertex i + 2 (left). */
#include <math.h>
#include "case.h"

static void draw(void) {
  glBegin(GL_TRIANGLE_FAN);
  glColor3f(1, 1, 1);
  glVertex2f(32, 32);
  for (int i = 0; i <= 7; ++i) {
    float a = (float)i * 0.785398f;
    glColor3f((float)(i & 1), (float)((i >> 1) & 1), (float)((i >> 2) & 1));
    glVertex2f(32.0f + 28.0f * cosf(a), 32.0f + 28.0f * sinf(a));
  }
  glEnd();
}

int main(int argc, char** argv) {
  case_init(argc, argv, 128, 64);
  case_flat_and_smooth(draw);
  return case_finish();
}
