/* All six user clip planes at once cut a smooth triangle into a hexagon-like shape. */
#include <math.h>
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_unit_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  GLint n;
  glGetIntegerv(GL_MAX_CLIP_PLANES, &n);
  log_int("GL_MAX_CLIP_PLANES >= 6", n >= 6);
  for (int i = 0; i < 6; ++i) {
    float a = (float)i * 1.0471976f;
    GLdouble eq[4] = {-cos(a), -sin(a), 0, 0.45};
    glClipPlane(GL_CLIP_PLANE0 + (GLenum)i, eq);
    glEnable(GL_CLIP_PLANE0 + (GLenum)i);
  }
  glBegin(GL_TRIANGLES);
  glColor3f(1, 0, 0);
  glVertex2f(-1, -1);
  glColor3f(0, 1, 0);
  glVertex2f(1, -1);
  glColor3f(0, 0, 1);
  glVertex2f(0, 1);
  glEnd();
  glClipPlane(GL_CLIP_PLANE0 + (GLenum)n, (const GLdouble[4]){0, 0, 0, 0});
  log_error("glClipPlane(GL_CLIP_PLANE0 + GL_MAX_CLIP_PLANES)");
  return case_finish();
}
