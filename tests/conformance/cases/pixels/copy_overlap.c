/* glCopyPixels with overlapping source and destination (shifted right, left, up and down by a
 * few pixels): the copy reads the whole source before writing. Also a source partly outside the
 * window. */
#include "case.h"

static void stripes(int x0, int y0) {
  for (int i = 0; i < 8; ++i) {
    glColor3f((i & 1) ? 1.0f : 0.2f, (i & 2) ? 1.0f : 0.2f, (i & 4) ? 1.0f : 0.2f);
    glRecti(x0 + i * 2, y0, x0 + i * 2 + 2, y0 + 16);
  }
  glColor3f(1, 1, 1);
  glRecti(x0, y0 + 12, x0 + 16, y0 + 14);
}

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  stripes(0, 0);
  stripes(32, 0);
  stripes(0, 32);
  stripes(40, 40);
  glRasterPos2i(3, 0);
  glCopyPixels(0, 0, 16, 16, GL_COLOR);
  glRasterPos2i(29, 0);
  glCopyPixels(32, 0, 16, 16, GL_COLOR);
  glRasterPos2i(0, 37);
  glCopyPixels(0, 32, 16, 16, GL_COLOR);
  glRasterPos2i(40, 36);
  glCopyPixels(40, 40, 16, 16, GL_COLOR);
  glRasterPos2i(20, 20);
  glCopyPixels(-8, -8, 16, 16, GL_COLOR);
  log_error("glCopyPixels overlap");
  return case_finish();
}
