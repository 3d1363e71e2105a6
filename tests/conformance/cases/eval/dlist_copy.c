/* glMap1 in a display list holds the control points of compile time; glEvalMesh1 and
 * glEvalCoord1 in a list evaluate the maps current at execution time. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 32, 32);
  case_pixel_projection();
  GLfloat pts[2][3] = {{2, 2, 0}, {30, 30, 0}};
  GLuint list = glGenLists(2);
  glNewList(list, GL_COMPILE);
  glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 2, &pts[0][0]);
  glEndList();
  pts[1][0] = 2; /* changed after compilation: the list keeps (30, 30) */
  glNewList(list + 1, GL_COMPILE);
  glMapGrid1f(4, 0, 1);
  glEvalMesh1(GL_POINT, 0, 4);
  glBegin(GL_POINTS);
  glEvalCoord1f(0.5f);
  glEnd();
  glEndList();
  glEnable(GL_MAP1_VERTEX_3);
  glCallList(list);
  GLfloat f[6];
  glGetMapfv(GL_MAP1_VERTEX_3, GL_COEFF, f);
  log_floats("coefficients after glCallList", 6, f);
  GLfloat buf[64];
  glFeedbackBuffer(64, GL_2D, buf);
  glRenderMode(GL_FEEDBACK);
  glCallList(list + 1);
  GLint n = glRenderMode(GL_RENDER);
  log_int("glRenderMode(GL_RENDER)", n);
  log_floats("points", n, buf);
  glPointSize(3);
  glCallList(list + 1);
  log_error("after the lists");
  return case_finish();
}
