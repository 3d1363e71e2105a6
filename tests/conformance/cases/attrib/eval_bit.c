/* GL_EVAL_BIT restores the map enables, GL_AUTO_NORMAL and the grids, not the maps' control
 * points; GL_ENABLE_BIT restores the map enables too. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 8, 8);
  const GLfloat pts[2][3] = {{0, 0, 0}, {1, 1, 1}};
  glMapGrid1f(4, 0, 2);
  glPushAttrib(GL_EVAL_BIT);
  glEnable(GL_MAP1_VERTEX_3);
  glEnable(GL_MAP2_COLOR_4);
  glEnable(GL_AUTO_NORMAL);
  glMapGrid1f(9, 1, 3);
  glMapGrid2f(5, 0, 1, 6, 2, 3);
  glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 2, &pts[0][0]);
  glPopAttrib();
  log_int("GL_MAP1_VERTEX_3", glIsEnabled(GL_MAP1_VERTEX_3));
  log_int("GL_MAP2_COLOR_4", glIsEnabled(GL_MAP2_COLOR_4));
  log_int("GL_AUTO_NORMAL", glIsEnabled(GL_AUTO_NORMAL));
  GLint n[2];
  GLfloat d[4];
  glGetIntegerv(GL_MAP1_GRID_SEGMENTS, n);
  log_int("GL_MAP1_GRID_SEGMENTS", n[0]);
  glGetFloatv(GL_MAP1_GRID_DOMAIN, d);
  log_floats("GL_MAP1_GRID_DOMAIN", 2, d);
  glGetIntegerv(GL_MAP2_GRID_SEGMENTS, n);
  log_ints("GL_MAP2_GRID_SEGMENTS", 2, n);
  glGetFloatv(GL_MAP2_GRID_DOMAIN, d);
  log_floats("GL_MAP2_GRID_DOMAIN", 4, d);
  GLint order;
  glGetMapiv(GL_MAP1_VERTEX_3, GL_ORDER, &order);
  log_int("GL_MAP1_VERTEX_3 order (not an attribute)", order);

  glEnable(GL_MAP1_VERTEX_4);
  glPushAttrib(GL_ENABLE_BIT);
  glDisable(GL_MAP1_VERTEX_4);
  glEnable(GL_MAP2_VERTEX_3);
  glEnable(GL_AUTO_NORMAL);
  glPopAttrib();
  log_int("GL_ENABLE_BIT: GL_MAP1_VERTEX_4", glIsEnabled(GL_MAP1_VERTEX_4));
  log_int("GL_ENABLE_BIT: GL_MAP2_VERTEX_3", glIsEnabled(GL_MAP2_VERTEX_3));
  log_int("GL_ENABLE_BIT: GL_AUTO_NORMAL", glIsEnabled(GL_AUTO_NORMAL));
  log_error("after the pops");
  return case_finish();
}
