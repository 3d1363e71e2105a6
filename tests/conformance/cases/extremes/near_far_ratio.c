/* Far/near ratios 3e2, 1e6, 1e8 and 1e10 (near 0.01, far up to 1e8): five nested quads drawn
 * in scrambled order keep their depth order in a 24-bit depth buffer. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  static const double nears[4] = {0.3, 1e-2, 1e-2, 1e-2}, fars[4] = {1e2, 1e4, 1e6, 1e8};
  static const GLfloat colours[5][3] = {{0, 0, 1}, {1, 0, 1}, {0, 1, 1}, {1, 1, 1}, {1, 0.5f, 0}};
  for (int k = 0; k < 4; ++k) {
    glViewport((k % 2) * 32, (k / 2) * 32, 32, 32);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-nears[k], nears[k], -nears[k], nears[k], nears[k], fars[k]);
    glMatrixMode(GL_MODELVIEW);
    for (int i = 0; i < 5; ++i) { /* far to near, drawn in scrambled order */
      int j = (i * 3) % 5;
      float d = 90.0f / (float)(1 << (2 * j)), s = d * (0.9f - 0.15f * (float)j);
      glColor3fv(colours[j]);
      glBegin(GL_QUADS);
      glVertex3f(-s, -s, -d);
      glVertex3f(s, -s, -d);
      glVertex3f(s, s, -d);
      glVertex3f(-s, s, -d);
      glEnd();
    }
  }
  return case_finish();
}
