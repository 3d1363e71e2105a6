/* Several viewports, one partly outside the window, and a huge one clamped to GL_MAX_VIEWPORT_DIMS.
 */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  glClear(GL_COLOR_BUFFER_BIT);
  static const GLint vps[3][4] = {{0, 0, 32, 32}, {32, 8, 24, 48}, {-16, 40, 48, 48}};
  for (int i = 0; i < 3; ++i) {
    glViewport(vps[i][0], vps[i][1], vps[i][2], vps[i][3]);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0);
    glVertex2f(-1, -1);
    glColor3f(0, 1, 0);
    glVertex2f(1, -1);
    glColor3f(0, 0, 1);
    glVertex2f(-1, 1);
    glEnd();
  }
  GLint vp[4], maxd[2];
  glGetIntegerv(GL_VIEWPORT, vp);
  log_ints("GL_VIEWPORT", 4, vp);
  glGetIntegerv(GL_MAX_VIEWPORT_DIMS, maxd);
  glViewport(0, 0, 1 << 30, 1 << 30);
  glGetIntegerv(GL_VIEWPORT, vp);
  log_int("huge viewport clamped to GL_MAX_VIEWPORT_DIMS", vp[2] == maxd[0] && vp[3] == maxd[1]);
  return case_finish();
}
