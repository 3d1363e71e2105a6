/* glMap1 for every target, evaluated with glEvalCoord1 and read back through feedback
 * (GL_4D_COLOR_TEXTURE): vertex 3 and 4, colour, texture coordinates 1..4 (the highest
 * dimension wins). eval/current_values checks the current values stay. */
#include "case.h"

static GLfloat buf[1024];

/* Logs window x, y, z, w and, when `colour`, the colour; then the texture coordinates. */
static void feed_parts(const char* what, float u, int colour) {
  glFeedbackBuffer(1024, GL_4D_COLOR_TEXTURE, buf);
  glRenderMode(GL_FEEDBACK);
  glBegin(GL_POINTS);
  glEvalCoord1f(u);
  glEnd();
  GLint n = glRenderMode(GL_RENDER);
  log_int(what, n);
  if (n != 13) return;
  log_floats("token, position", 5, buf);
  if (colour) log_floats("colour", 4, buf + 5);
  log_floats("texture coordinates", 4, buf + 9);
}

static void feed(const char* what, float u) {
  feed_parts(what, u, 1);
}

int main(int argc, char** argv) {
  case_init(argc, argv, 32, 32);
  case_pixel_projection();
  /* A cubic from (4, 4) to (28, 20) over the domain [1, 3]. */
  const GLfloat v3[4][3] = {{4, 4, 0}, {12, 28, 0.5f}, {20, -4, -0.5f}, {28, 20, 0}};
  glMap1f(GL_MAP1_VERTEX_3, 1, 3, 3, 4, &v3[0][0]);
  glEnable(GL_MAP1_VERTEX_3);
  feed("vertex 3 at u = 1", 1);
  feed("vertex 3 at u = 2", 2);
  feed("vertex 3 at u = 2.5", 2.5f);
  feed("vertex 3 at u = 3", 3);
  feed("vertex 3 at u = 4 (extrapolated)", 4);
  const GLdouble v4[3][4] = {{4, 4, 0, 1}, {16, 32, 0, 2}, {28, 4, 0, 1}};
  glMap1d(GL_MAP1_VERTEX_4, 0, 1, 4, 3, &v4[0][0]);
  glEnable(GL_MAP1_VERTEX_4);
  feed("vertex 4 (wins over vertex 3) at u = 0.5", 0.5f);
  glDisable(GL_MAP1_VERTEX_4);
  const GLfloat c[2][4] = {{1, 0, 0, 1}, {0, 0, 1, 0}};
  glMap1f(GL_MAP1_COLOR_4, 0, 1, 4, 2, &c[0][0]);
  glEnable(GL_MAP1_COLOR_4);
  feed("colour at u = 0.25 (vertex domain [1, 3]: u = 0.25 extrapolates it)", 0.25f);
  glDisable(GL_MAP1_COLOR_4);
  const GLfloat t1[2] = {0, 8};
  const GLfloat t2[2][2] = {{1, 2}, {3, 4}};
  const GLfloat t3[2][3] = {{1, 2, 3}, {5, 6, 7}};
  const GLfloat t4[2][4] = {{1, 2, 3, 4}, {2, 4, 6, 8}};
  glMap1f(GL_MAP1_TEXTURE_COORD_1, 1, 3, 1, 2, t1);
  glMap1f(GL_MAP1_TEXTURE_COORD_2, 1, 3, 2, 2, &t2[0][0]);
  glMap1f(GL_MAP1_TEXTURE_COORD_3, 1, 3, 3, 2, &t3[0][0]);
  glMap1f(GL_MAP1_TEXTURE_COORD_4, 1, 3, 4, 2, &t4[0][0]);
  glEnable(GL_MAP1_TEXTURE_COORD_1);
  feed_parts("texture coord 1 at u = 2", 2, 0);
  glEnable(GL_MAP1_TEXTURE_COORD_2);
  feed_parts("texture coord 2 at u = 2", 2, 0);
  glEnable(GL_MAP1_TEXTURE_COORD_3);
  feed_parts("texture coord 3 at u = 2", 2, 0);
  glEnable(GL_MAP1_TEXTURE_COORD_4);
  feed_parts("texture coord 4 at u = 2", 2, 0);
  const GLfloat idx[2] = {3, 5};
  glMap1f(GL_MAP1_INDEX, 1, 3, 1, 2, idx);
  glEnable(GL_MAP1_INDEX);
  const GLfloat nrm[2][3] = {{1, 0, 0}, {0, 1, 0}};
  glMap1f(GL_MAP1_NORMAL, 1, 3, 3, 2, &nrm[0][0]);
  glEnable(GL_MAP1_NORMAL);
  glColor4f(0.5f, 0.5f, 0.5f, 0.5f);
  glTexCoord4f(9, 9, 9, 9);
  glNormal3f(0, 0, -1);
  glIndexf(7);
  feed("all maps at u = 3", 3);
  /* Without a vertex map nothing is generated. */
  glDisable(GL_MAP1_VERTEX_3);
  feed("no vertex map", 2);
  /* The curve, drawn. */
  glEnable(GL_MAP1_VERTEX_3);
  glDisable(GL_MAP1_TEXTURE_COORD_1);
  glDisable(GL_MAP1_TEXTURE_COORD_2);
  glDisable(GL_MAP1_TEXTURE_COORD_3);
  glDisable(GL_MAP1_TEXTURE_COORD_4);
  glEnable(GL_MAP1_COLOR_4);
  glMap1f(GL_MAP1_COLOR_4, 1, 3, 4, 2, &c[0][0]);
  glBegin(GL_LINE_STRIP);
  for (int i = 0; i <= 16; ++i) glEvalCoord1f(1.0f + 2.0f * (float)i / 16.0f);
  glEnd();
  log_error("after evaluation");
  return case_finish();
}
