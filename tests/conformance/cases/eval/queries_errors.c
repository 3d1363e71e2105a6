/* glGetMap (GL_COEFF, GL_ORDER, GL_DOMAIN) for initial and defined maps in d, f and i;
 * GL_MAX_EVAL_ORDER, the grid queries, the map enables, and the errors of glMap1/glMap2
 * (order, stride, u1 == u2, target), glGetMap and glMapGrid2. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 8, 8);
  GLint i4[4];
  GLfloat f[64];
  GLdouble d[64];
  glGetIntegerv(GL_MAX_EVAL_ORDER, i4);
  log_int("GL_MAX_EVAL_ORDER", i4[0]);
  const GLenum targets1[] = {
      GL_MAP1_VERTEX_3,        GL_MAP1_VERTEX_4,        GL_MAP1_INDEX,
      GL_MAP1_COLOR_4,         GL_MAP1_NORMAL,          GL_MAP1_TEXTURE_COORD_1,
      GL_MAP1_TEXTURE_COORD_2, GL_MAP1_TEXTURE_COORD_3, GL_MAP1_TEXTURE_COORD_4};
  for (int t = 0; t < 9; ++t) {
    for (int i = 0; i < 4; ++i) f[i] = 0;
    glGetMapfv(targets1[t], GL_COEFF, f);
    log_floats("initial GL_MAP1 coefficients (up to 4 of them)", 4, f);
    glGetMapiv(targets1[t] + 0x20, GL_ORDER, i4); /* the matching GL_MAP2 target */
    log_ints("initial GL_MAP2 order", 2, i4);
    GLboolean on;
    glGetBooleanv(targets1[t], &on);
    log_int("enabled", on);
  }
  for (int i = 0; i < 64; ++i) f[i] = -9;
  glGetMapfv(GL_MAP1_COLOR_4, GL_COEFF, f);
  log_floats("GL_MAP1_COLOR_4 coefficients (4 written)", 6, f);
  glGetMapdv(GL_MAP2_VERTEX_4, GL_DOMAIN, d);
  log_doubles("initial GL_MAP2_VERTEX_4 domain", 4, d);

  const GLdouble pts[2][3][3] = {{{0.25, 1.5, 2.75}, {3, 4, 5}, {6, 7, 8}},
                                 {{-1, -2, -3}, {-4, -5, -6}, {-7.5, -8, -9}}};
  glMap2d(GL_MAP2_NORMAL, -1, 1, 9, 2, 2, 4, 3, 3, &pts[0][0][0]);
  log_error("glMap2d(GL_MAP2_NORMAL, uorder 2, vorder 3)");
  glGetMapdv(GL_MAP2_NORMAL, GL_COEFF, d);
  log_doubles("GL_MAP2_NORMAL coefficients", 18, d);
  glGetMapiv(GL_MAP2_NORMAL, GL_COEFF, i4);
  log_ints("GL_MAP2_NORMAL coefficients as integers (first 4)", 4, i4);
  glGetMapiv(GL_MAP2_NORMAL, GL_ORDER, i4);
  log_ints("GL_MAP2_NORMAL order", 2, i4);
  glGetMapfv(GL_MAP2_NORMAL, GL_DOMAIN, f);
  log_floats("GL_MAP2_NORMAL domain", 4, f);
  const GLfloat line[3][4] = {{1, 2, 3, 4}, {5, 6, 7, 8}, {9, 10, 11, 12}};
  glMap1f(GL_MAP1_TEXTURE_COORD_2, 2, 5, 4, 3, &line[0][0]); /* stride 4 > 2 components */
  glGetMapfv(GL_MAP1_TEXTURE_COORD_2, GL_COEFF, f);
  log_floats("GL_MAP1_TEXTURE_COORD_2 coefficients (stride 4)", 6, f);
  glGetMapiv(GL_MAP1_TEXTURE_COORD_2, GL_DOMAIN, i4);
  log_ints("GL_MAP1_TEXTURE_COORD_2 domain as integers", 2, i4);

  glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 0, &line[0][0]);
  log_error("glMap1f order 0");
  GLfloat big[31 * 3] = {0};
  glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 31, big);
  log_error("glMap1f order 31");
  glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 30, big);
  log_error("glMap1f order 30");
  glMap1f(GL_MAP1_VERTEX_3, 0, 1, 2, 2, big);
  log_error("glMap1f stride 2 for 3 components");
  glMap1f(GL_MAP1_VERTEX_3, 1, 1, 3, 2, big);
  log_error("glMap1f u1 == u2");
  glMap1f(GL_MAP2_VERTEX_3, 0, 1, 3, 2, big);
  log_error("glMap1f(GL_MAP2_VERTEX_3)");
  glMap2f(GL_MAP1_VERTEX_3, 0, 1, 3, 2, 0, 1, 6, 2, big);
  log_error("glMap2f(GL_MAP1_VERTEX_3)");
  glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 2, 0.5f, 0.5f, 6, 2, big);
  log_error("glMap2f v1 == v2");
  glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 2, 0, 1, 2, 2, big);
  log_error("glMap2f vstride 2");
  glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 2, 0, 1, 6, 0, big);
  log_error("glMap2f vorder 0");
  glGetMapiv(GL_MAP1_VERTEX_3, GL_ORDER, i4);
  log_int("GL_MAP1_VERTEX_3 order after the errors", i4[0]);
  glGetMapfv(GL_MAP1_VERTEX_3, GL_MAP1_VERTEX_3, f);
  log_error("glGetMapfv bad query");
  glGetMapfv(GL_VERTEX_ARRAY, GL_COEFF, f);
  log_error("glGetMapfv bad target");
  glMapGrid2f(0, 0, 1, 1, 0, 1);
  log_error("glMapGrid2f un 0");
  glMapGrid2f(3, 0.5f, 1, 4, 1, -1);
  GLint segs[2];
  GLfloat dom[4];
  glGetIntegerv(GL_MAP2_GRID_SEGMENTS, segs);
  glGetFloatv(GL_MAP2_GRID_DOMAIN, dom);
  log_ints("GL_MAP2_GRID_SEGMENTS", 2, segs);
  log_floats("GL_MAP2_GRID_DOMAIN", 4, dom);
  glBegin(GL_POINTS);
  glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 2, big);
  glEnd();
  log_error("glMap1f inside glBegin/glEnd");
  return case_finish();
}
