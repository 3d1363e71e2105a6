/* A 16-bit depth buffer: in each band a yellow quad lies slightly in front of a blue one, at
 * distances 2 to 58 with gaps 0.002 to 0.016; far bands z-fight where 16 bits cannot separate
 * them (both Mesa drivers use the same Z16 format, so the pattern is comparable). */
#include "case.h"

static void band(float ys, float x1, float d) { /* screen-space band at eye distance d */
  glBegin(GL_QUADS);
  glVertex3f(-d, ys * d, -d);
  glVertex3f(x1 * d, ys * d, -d);
  glVertex3f(x1 * d, (ys + 0.2f) * d, -d);
  glVertex3f(-d, (ys + 0.2f) * d, -d);
  glEnd();
}

int main(int argc, char** argv) {
  case_init_ext(argc, argv, 64, 64, OSMESA_RGBA, GL_UNSIGNED_BYTE, 16, 0, 0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glMatrixMode(GL_PROJECTION);
  glFrustum(-1, 1, -1, 1, 1, 100);
  glMatrixMode(GL_MODELVIEW);
  for (int i = 0; i < 8; ++i) {
    float d = 2.0f + (float)i * 8, ys = -1.0f + (float)i * 0.25f;
    glColor3f(0, 0, 1);
    band(ys, 1, d);
    glColor3f(1, 1, 0);
    band(ys, 0.3f, d - 0.002f * (float)(i + 1));
  }
  return case_finish();
}
