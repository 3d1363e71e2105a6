/* Watertightness: a 64-triangle fan with an off-centre hub covers its disc with no gaps. */
#include <math.h>
#include "case.h"

static int count_colour(int x0, int y0, int x1, int y1, const GLubyte* rgb) {
  int n = 0;
  GLubyte px[4];
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      glReadPixels(x, y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
      n += px[0] == rgb[0] && px[1] == rgb[1] && px[2] == rgb[2];
    }
  return n;
}

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  glShadeModel(GL_FLAT);
  glBegin(GL_TRIANGLE_FAN);
  glColor3f(1, 0, 0);
  glVertex2f(23.37f, 40.11f);
  for (int i = 0; i <= 64; ++i) {
    float a = (float)i * 0.0981748f;
    glColor3ub((GLubyte)(i & 1 ? 255 : 0), (GLubyte)(i & 1 ? 0 : 255), 0);
    glVertex2f(32.13f + 30.3f * cosf(a), 31.77f + 30.3f * sinf(a));
  }
  glEnd();
  static const GLubyte clear[3] = {0, 0, 0};
  log_int("clear pixels inside the inscribed square", count_colour(12, 12, 52, 52, clear));
  return case_finish();
}
