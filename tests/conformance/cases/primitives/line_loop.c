/* GL_LINE_LOOP: a pentagon whose closing segment (last -> first vertex) takes the first
 * vertex's colour under flat shading (left); smooth on the right. */
#include <math.h>
#include "case.h"

static void draw(void) {
  glBegin(GL_LINE_LOOP);
  for (int i = 0; i < 5; ++i) {
    float a = 0.3f + (float)i * 1.2566371f;
    glColor3f(i == 0 ? 1.0f : 0.2f, (float)i / 4.0f, 1.0f - (float)i / 4.0f);
    glVertex2f(32.0f + 27.0f * cosf(a), 32.0f + 27.0f * sinf(a));
  }
  glEnd();
}

int main(int argc, char** argv) {
  case_init(argc, argv, 128, 64);
  case_flat_and_smooth(draw);
  return case_finish();
}
