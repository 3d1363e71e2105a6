/* Meshes larger than one batch (GL 1.5 5.1): glEvalMesh1(GL_LINE) over 20000 grid points,
 * glEvalMesh1(GL_POINT) with 20001 points and glEvalMesh2(GL_FILL) with 9000 quads in a row draw
 * every one of them (the stipple across batches: eval/mesh_stipple). */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 96, 64);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  /* A line from (4.25, 8.5) to (91.75, 8.5) evaluated at 20001 points. */
  static const GLfloat line[2][3] = {{4.25f, 8.5f, 0}, {91.75f, 8.5f, 0}};
  glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 2, &line[0][0]);
  glEnable(GL_MAP1_VERTEX_3);
  glMapGrid1f(20000, 0, 1);
  glColor3f(1, 1, 1);
  glEvalMesh1(GL_LINE, 0, 20000);
  /* The same line's points, one pixel higher (20001 points on 88 pixels). */
  glTranslatef(0, 4, 0);
  glColor3f(1, 1, 0);
  glEvalMesh1(GL_POINT, 0, 20000);
  glLoadIdentity();
  /* A smooth-coloured strip of 9000 quads. */
  static const GLfloat patch[2][2][3] = {{{4, 24, 0}, {4, 56, 0}}, {{92, 24, 0}, {92, 56, 0}}};
  static const GLfloat colors[2][2][4] = {{{1, 0, 0, 1}, {0, 1, 0, 1}},
                                          {{0, 0, 1, 1}, {1, 1, 1, 1}}};
  glMap2f(GL_MAP2_VERTEX_3, 0, 1, 6, 2, 0, 1, 3, 2, &patch[0][0][0]);
  glMap2f(GL_MAP2_COLOR_4, 0, 1, 8, 2, 0, 1, 4, 2, &colors[0][0][0]);
  glEnable(GL_MAP2_VERTEX_3);
  glEnable(GL_MAP2_COLOR_4);
  glShadeModel(GL_SMOOTH);
  glMapGrid2f(9000, 0, 1, 1, 0, 1);
  glEvalMesh2(GL_FILL, 0, 9000, 0, 1);
  log_error("after the meshes");
  return case_finish();
}
