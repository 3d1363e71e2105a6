/* Sliver triangles: a fan of 90 triangles spanning 1 degree each, and needle-thin long triangles.
 */
#include <math.h>
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  glBegin(GL_TRIANGLE_FAN);
  glColor3f(1, 1, 1);
  glVertex2f(2.3f, 2.7f);
  for (int i = 0; i <= 90; ++i) {
    float a = (float)i * 0.01745329f;
    glColor3f((float)(i & 1), (float)((i >> 1) & 1), (float)((i >> 2) & 1));
    glVertex2f(2.3f + 60 * cosf(a), 2.7f + 60 * sinf(a));
  }
  glEnd();
  glColor3f(1, 0.5f, 0);
  glBegin(GL_TRIANGLES);
  for (int i = 0; i < 8; ++i) {
    float y = 40.0f + (float)i * 2.9f;
    glVertex2f(30, y);
    glVertex2f(62, y + 0.1f * (float)i);
    glVertex2f(62, y + 0.05f + 0.1f * (float)i);
  }
  glEnd();
  return case_finish();
}
