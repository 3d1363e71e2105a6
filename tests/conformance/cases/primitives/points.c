/* GL_POINTS at pixel centres, on pixel corners and at fractional positions (size 1). */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  glBegin(GL_POINTS);
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) {
      glColor3f((float)x / 15.0f, (float)y / 15.0f, 1.0f);
      glVertex2f(2.0f + (float)x * 4.0f + (float)x / 16.0f,
                 2.0f + (float)y * 4.0f + (float)y / 16.0f);
    }
  glEnd();
  return case_finish();
}
