/* A 32x32 polygon stipple (checker of 4x4 blocks with a diagonal) anchored at the window origin. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  GLubyte mask[128];
  for (int y = 0; y < 32; ++y)
    for (int b = 0; b < 4; ++b) {
      GLubyte v = ((y / 4) & 1) ? 0xF0 : 0x0F;
      if (b == y / 8) v = (GLubyte)(v | (0x80 >> (y % 8)));
      mask[y * 4 + b] = v;
    }
  glPolygonStipple(mask);
  glEnable(GL_POLYGON_STIPPLE);
  glBegin(GL_TRIANGLES);
  glColor3f(1, 0, 0);
  glVertex2f(2, 2);
  glColor3f(0, 1, 0);
  glVertex2f(62, 10);
  glColor3f(0, 0, 1);
  glVertex2f(20, 62);
  glEnd();
  GLubyte got[128];
  glGetPolygonStipple(got);
  log_bytes("first stipple rows", 16, got);
  return case_finish();
}
