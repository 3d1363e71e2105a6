/* GL_TRIANGLE_STRIP: alternating windings share edges; flat takes vertex i + 2 (left). */
#include "case.h"

static void draw(void) {
  glBegin(GL_TRIANGLE_STRIP);
  for (int i = 0; i < 10; ++i) {
    glColor3f((float)(i & 1), (float)((i >> 1) & 1), (float)((i >> 2) & 1) * 0.5f + 0.5f);
    glVertex2f(4.0f + (float)(i / 2) * 13.0f + (float)(i & 1) * 4.0f, (i & 1) ? 56.0f : 8.0f);
  }
  glEnd();
}

int main(int argc, char** argv) {
  case_init(argc, argv, 128, 64);
  case_flat_and_smooth(draw);
  return case_finish();
}
