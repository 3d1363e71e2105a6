/* Aliased points of sizes 1 to 4 at integer and half-integer window coordinates (GL 1.5 §3.3):
 * an odd size centres its square on (floor(xw) + 1/2, floor(yw) + 1/2), an even size on
 * (floor(xw + 1/2), floor(yw + 1/2)), so every point here sits exactly on a tie. The buffer is
 * 96 x 80 and glOrtho matches it, so the window coordinates are exact in real arithmetic; with
 * those sizes 2/96 and 2/80 are not exact in float, and single-precision clip coordinates land
 * a hair either side of the tie. Logs the pixel box each point covers. */
#include <stdio.h>

#include "case.h"

enum { W = 96, H = 80, COLS = 10, ROWS = 8 };

int main(int argc, char** argv) {
  case_init(argc, argv, W, H);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  for (int row = 0; row < ROWS; ++row) {
    const int size = 1 + row / 2;
    const float half = (row % 2) ? 0.5f : 0.0f;
    glPointSize((float)size);
    glBegin(GL_POINTS);
    for (int col = 0; col < COLS; ++col) {
      glColor3ub((GLubyte)(20 * (col + 1)), (GLubyte)(30 * (row + 1)), 255);
      glVertex2f(4.0f + 9.0f * (float)col + half, 4.0f + 10.0f * (float)row + half);
    }
    glEnd();
  }
  log_error("after the points");

  static GLubyte px[H][W][4];
  glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, px);
  for (int row = 0; row < ROWS; ++row)
    for (int col = 0; col < COLS; ++col) {
      GLint box[4] = {W, H, -1, -1}; /* x0 y0 x1 y1 */
      for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x)
          if (px[y][x][0] == 20 * (col + 1) && px[y][x][1] == 30 * (row + 1)) {
            if (x < box[0]) box[0] = x;
            if (y < box[1]) box[1] = y;
            if (x > box[2]) box[2] = x;
            if (y > box[3]) box[3] = y;
          }
      char name[32];
      snprintf(name, sizeof name, "size %d%s col %d", 1 + row / 2, (row % 2) ? " half" : "", col);
      log_ints(name, 4, box);
    }
  return case_finish();
}
