/* Triangles smaller than a pixel at sub-pixel offsets: drawn only where they cover a pixel centre.
 */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  glBegin(GL_TRIANGLES);
  for (int j = 0; j < 16; ++j)
    for (int i = 0; i < 16; ++i) {
      float x = 2.0f + (float)i * 4 + (float)i / 16.0f, y = 2.0f + (float)j * 4 + (float)j / 16.0f;
      float s = 0.3f + 0.05f * (float)((i + j) % 8);
      glColor3f((float)i / 15.0f, (float)j / 15.0f, 1);
      glVertex2f(x, y);
      glVertex2f(x + s, y);
      glVertex2f(x, y + s);
    }
  glEnd();
  return case_finish();
}
