/* GL_QUAD_STRIP: quad i is vertices 2i, 2i+1, 2i+3, 2i+2; flat takes vertex 2i + 3 (left). */
#include "case.h"

static void draw(void) {
  glBegin(GL_QUAD_STRIP);
  for (int i = 0; i < 5; ++i) {
    glColor3f((float)(i & 1), (float)((i >> 1) & 1), 1.0f - (float)i / 4.0f);
    glVertex2f(4.0f + (float)i * 14.0f, 60.0f - (float)i * 3.0f);
    glColor3f(1.0f - (float)(i & 1), 0.5f, (float)i / 4.0f);
    glVertex2f(4.0f + (float)i * 14.0f, 4.0f + (float)i * 3.0f);
  }
  glEnd();
}

int main(int argc, char** argv) {
  case_init(argc, argv, 128, 64);
  case_flat_and_smooth(draw);
  return case_finish();
}
