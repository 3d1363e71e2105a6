/* GL_POLYGON: a convex heptagon; flat takes the first vertex's colour (left, spec table 2.9). */
#include <math.h>
#include "case.h"

static void draw(void) {
  glBegin(GL_POLYGON);
  for (int i = 0; i < 7; ++i) {
    float a = 0.2f + (float)i * 0.8975979f;
    glColor3f(i == 0 ? 1.0f : 0.1f, (float)i / 6.0f, 0.4f);
    glVertex2f(32.0f + 28.0f * cosf(a), 32.0f + 28.0f * sinf(a));
  }
  glEnd();
}

int main(int argc, char** argv) {
  case_init(argc, argv, 128, 64);
  case_flat_and_smooth(draw);
  return case_finish();
}
