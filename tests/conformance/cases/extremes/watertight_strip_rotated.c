/* Watertightness under rotation: a triangle strip mesh rotated by 17 degrees leaves no gaps. */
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
  glTranslatef(32, 32, 0);
  glRotatef(17, 0, 0, 1);
  for (int j = 0; j < 10; ++j) {
    glBegin(GL_TRIANGLE_STRIP);
    for (int i = 0; i <= 10; ++i) {
      glColor3ub((GLubyte)(((i + j) & 1) * 255), 128, (GLubyte)((j & 1) * 255));
      glVertex2f(-20.0f + (float)i * 4, -20.0f + (float)(j + 1) * 4);
      glVertex2f(-20.0f + (float)i * 4, -20.0f + (float)j * 4);
    }
    glEnd();
  }
  glLoadIdentity();
  static const GLubyte clear[3] = {0, 0, 0};
  log_int("clear pixels inside the rotated mesh", count_colour(22, 22, 42, 42, clear));
  return case_finish();
}
