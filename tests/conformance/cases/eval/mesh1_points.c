/* glMapGrid1 + glEvalMesh1 (GL_LINE and GL_POINT) and glEvalPoint1, compared through feedback:
 * the mesh is the Begin/End sequence of glEvalPoint1 the specification gives. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 32);
  case_pixel_projection();
  const GLfloat v[3][3] = {{4, 4, 0}, {32, 56, 0}, {60, 4, 0}};
  const GLfloat c[2][4] = {{1, 1, 0, 1}, {0, 1, 1, 1}};
  glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 3, &v[0][0]);
  glMap1f(GL_MAP1_COLOR_4, 0, 1, 4, 2, &c[0][0]);
  glEnable(GL_MAP1_VERTEX_3);
  glEnable(GL_MAP1_COLOR_4);
  glMapGrid1f(10, 0, 1);
  GLfloat buf[256];
  glFeedbackBuffer(256, GL_2D, buf);
  glRenderMode(GL_FEEDBACK);
  glEvalMesh1(GL_POINT, 2, 5);
  glPassThrough(0);
  glBegin(GL_POINTS);
  for (int i = 2; i <= 5; ++i) glEvalPoint1(i);
  glEnd();
  GLint n = glRenderMode(GL_RENDER);
  log_int("glRenderMode(GL_RENDER)", n);
  log_floats("mesh points, pass-through, the same by glEvalPoint1", n, buf);
  GLint segs;
  GLfloat dom[2];
  glMapGrid1d(5, 1.0, 0.0); /* a reversed grid is allowed */
  glGetIntegerv(GL_MAP1_GRID_SEGMENTS, &segs);
  glGetFloatv(GL_MAP1_GRID_DOMAIN, dom);
  log_int("GL_MAP1_GRID_SEGMENTS", segs);
  log_floats("GL_MAP1_GRID_DOMAIN", 2, dom);
  glMapGrid1f(0, 0, 1);
  log_error("glMapGrid1f(0, ...)");
  glEvalMesh1(GL_FILL, 0, 1);
  log_error("glEvalMesh1(GL_FILL)");
  glMapGrid1f(20, 0, 1);
  glEvalMesh1(GL_LINE, 0, 20);
  glPointSize(3);
  glDisable(GL_MAP1_COLOR_4);
  glColor3f(1, 0, 1);
  glEvalMesh1(GL_POINT, 0, 20);
  log_error("after the meshes");
  return case_finish();
}
