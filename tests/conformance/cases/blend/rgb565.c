/* Blending into an RGB 565 buffer (no destination alpha: DST_ALPHA reads 1). */
#include "case.h"

int main(int argc, char** argv) {
  case_init_ext(argc, argv, 64, 32, OSMESA_RGB_565, GL_UNSIGNED_SHORT_5_6_5, 0, 0, 0);
  case_pixel_projection();
  glClearColor(0.2f, 0.5f, 0.8f, 0);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glColor4f(1, 0.5f, 0, 0.5f);
  glRectf(2, 2, 30, 30);
  glBlendFunc(GL_ONE_MINUS_DST_ALPHA, GL_DST_ALPHA);
  glColor4f(1, 0, 1, 1);
  glRectf(34, 2, 62, 30); /* factor 0 and 1: the destination stays */
  return case_finish();
}
