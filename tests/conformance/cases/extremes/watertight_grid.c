/* Watertightness: a 12 x 12 grid of quads on jittered vertices, alternating colours, has no gaps.
 */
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
  float vx[13][13], vy[13][13];
  for (int j = 0; j <= 12; ++j)
    for (int i = 0; i <= 12; ++i) { /* deterministic jitter, border kept straight */
      float jx = (i == 0 || i == 12) ? 0 : (float)((i * 7 + j * 13) % 11) / 11.0f - 0.5f;
      float jy = (j == 0 || j == 12) ? 0 : (float)((i * 5 + j * 3) % 9) / 9.0f - 0.5f;
      vx[j][i] = 2.1f + (float)i * 5 + jx * 3.1f;
      vy[j][i] = 2.3f + (float)j * 5 + jy * 3.1f;
    }
  glBegin(GL_QUADS);
  for (int j = 0; j < 12; ++j)
    for (int i = 0; i < 12; ++i) {
      if ((i + j) & 1)
        glColor3ub(255, 255, 0);
      else
        glColor3ub(0, 0, 255);
      glVertex2f(vx[j][i], vy[j][i]);
      glVertex2f(vx[j][i + 1], vy[j][i + 1]);
      glVertex2f(vx[j + 1][i + 1], vy[j + 1][i + 1]);
      glVertex2f(vx[j + 1][i], vy[j + 1][i]);
    }
  glEnd();
  static const GLubyte clear[3] = {0, 0, 0};
  log_int("clear pixels inside the grid", count_colour(3, 3, 62, 62, clear));
  return case_finish();
}
