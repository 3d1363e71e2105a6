/* gluProject and gluUnProject round trip; a marker is drawn where the point projects. */
#include <GL/glu.h>
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  glClear(GL_COLOR_BUFFER_BIT);
  GLdouble mv[16], pr[16], wx, wy, wz, ox, oy, oz;
  GLint vp[4];
  glMatrixMode(GL_PROJECTION);
  gluPerspective(50, 1, 0.5, 10);
  glMatrixMode(GL_MODELVIEW);
  gluLookAt(0, 1, 3, 0, 0, 0, 0, 1, 0);
  glGetDoublev(GL_MODELVIEW_MATRIX, mv);
  glGetDoublev(GL_PROJECTION_MATRIX, pr);
  glGetIntegerv(GL_VIEWPORT, vp);
  GLint ok = gluProject(0.5, 0.25, -0.5, mv, pr, vp, &wx, &wy, &wz);
  log_int("gluProject", ok);
  log_doubles("window coordinates", 3, (GLdouble[3]){wx, wy, wz});
  ok = gluUnProject(wx, wy, wz, mv, pr, vp, &ox, &oy, &oz);
  log_int("gluUnProject", ok);
  log_doubles("object coordinates back", 3, (GLdouble[3]){ox, oy, oz});
  static const GLdouble zero[16] = {0};
  log_int("gluUnProject with a singular matrix",
          gluUnProject(1, 1, 0.5, zero, pr, vp, &ox, &oy, &oz));
  glColor3f(1, 1, 0);
  glPointSize(5);
  glBegin(GL_POINTS);
  glVertex3f(0.5f, 0.25f, -0.5f);
  glEnd();
  return case_finish();
}
