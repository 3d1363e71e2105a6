/* GL_POLYGON_OFFSET_LINE and _POINT act on polygons in those modes, over a z-fighting base. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  glClear(GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glColor3f(0.3f, 0.3f, 0.3f);
  glRectf(0, 0, 64, 64);
  glPolygonOffset(0, -4);
  glEnable(GL_POLYGON_OFFSET_LINE);
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  glColor3f(1, 0.5f, 0);
  glRectf(6, 6, 30, 58); /* drawn: offset towards the viewer */
  glEnable(GL_POLYGON_OFFSET_POINT);
  glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
  glPointSize(3);
  glColor3f(0, 1, 1);
  glRectf(36, 6, 58, 58);
  glDisable(GL_POLYGON_OFFSET_POINT);
  glColor3f(1, 0, 0);
  glRectf(40, 20, 54, 44); /* not offset: fails GL_LESS against the base */
  return case_finish();
}
