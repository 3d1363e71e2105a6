/* GL_POLYGON_SMOOTH (GL 1.5 3.5.6): a fragment wherever a triangle meets a pixel's square, alpha
 * multiplied by the covered area; blended over black with GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA.
 * Left: GL_NICEST, right: GL_FASTEST (both allowed to differ only in the coverage estimate). */
#include "case.h"

static void triangles(float x0) {
  glBegin(GL_TRIANGLES);
  glColor3f(1, 0.5f, 0.2f);
  glVertex2f(x0 + 2.3f, 3.1f);
  glVertex2f(x0 + 29.6f, 9.4f);
  glVertex2f(x0 + 11.2f, 29.7f);
  glColor3f(0.3f, 1, 0.6f);
  glVertex2f(x0 + 18.5f, 31.2f);
  glVertex2f(x0 + 30.8f, 14.3f);
  glVertex2f(x0 + 29.9f, 60.6f);
  glColor3f(0.4f, 0.6f, 1);
  glVertex2f(x0 + 3.0f, 36.0f);
  glVertex2f(x0 + 15.0f, 36.0f);
  glVertex2f(x0 + 3.0f, 48.0f);
  glColor3f(1, 1, 1); /* a sliver */
  glVertex2f(x0 + 2.0f, 58.0f);
  glVertex2f(x0 + 28.0f, 60.0f);
  glVertex2f(x0 + 2.0f, 58.4f);
  glEnd();
}

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_POLYGON_SMOOTH);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glHint(GL_POLYGON_SMOOTH_HINT, GL_NICEST);
  triangles(0);
  glHint(GL_POLYGON_SMOOTH_HINT, GL_FASTEST);
  triangles(32);
  GLint hint;
  glGetIntegerv(GL_POLYGON_SMOOTH_HINT, &hint);
  log_int("GL_POLYGON_SMOOTH_HINT is GL_FASTEST", hint == GL_FASTEST);
  log_int("GL_POLYGON_SMOOTH", glIsEnabled(GL_POLYGON_SMOOTH));
  log_error("after drawing");
  return case_finish();
}
