/* GL_LINE_STRIP: a zig-zag, flat (left: each segment takes its second vertex's colour) and
 * smooth (right). */
#include "case.h"

static void draw(void) {
  glBegin(GL_LINE_STRIP);
  for (int i = 0; i < 12; ++i) {
    glColor3f((float)(i % 3 == 0), (float)(i % 3 == 1), (float)(i % 3 == 2));
    glVertex2f(4.0f + (float)i * 5.0f, (i & 1) ? 58.0f : 6.0f + (float)i);
  }
  glEnd();
}

int main(int argc, char** argv) {
  case_init(argc, argv, 128, 64);
  case_flat_and_smooth(draw);
  return case_finish();
}
