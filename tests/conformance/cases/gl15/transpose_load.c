/* glLoadTransposeMatrixf/d equal glLoadMatrix of the transpose, on the modelview and projection
 * stacks; GL_TRANSPOSE_*_MATRIX read them back transposed. */
#define GL_GLEXT_PROTOTYPES
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  glClear(GL_COLOR_BUFFER_BIT);
  /* Row-major: an orthographic projection of [0,64]^2 and a translate+rotate. */
  static const GLdouble proj[16] = {2.0 / 64, 0, 0,  -1, 0, 2.0 / 64, 0, -1,
                                    0,        0, -1, 0,  0, 0,        0, 1};
  static const GLfloat mv[16] = {0, -1, 0, 48, 1, 0, 0, 8, 0, 0, 1, 0, 0, 0, 0, 1};
  glMatrixMode(GL_PROJECTION);
  glLoadTransposeMatrixd(proj);
  glMatrixMode(GL_MODELVIEW);
  glLoadTransposeMatrixf(mv);
  log_error("glLoadTransposeMatrix");
  GLfloat m[16];
  glGetFloatv(GL_MODELVIEW_MATRIX, m);
  log_floats("GL_MODELVIEW_MATRIX", 16, m);
  glGetFloatv(GL_TRANSPOSE_MODELVIEW_MATRIX, m);
  log_floats("GL_TRANSPOSE_MODELVIEW_MATRIX", 16, m);
  GLdouble d[16];
  glGetDoublev(GL_TRANSPOSE_PROJECTION_MATRIX, d);
  log_doubles("GL_TRANSPOSE_PROJECTION_MATRIX", 16, d);
  glBegin(GL_TRIANGLES);
  glColor3f(1, 0, 0);
  glVertex2f(0, 0);
  glColor3f(0, 1, 0);
  glVertex2f(40, 0);
  glColor3f(0, 0, 1);
  glVertex2f(0, 20);
  glEnd();
  glBegin(GL_POINTS);
  glLoadTransposeMatrixf(mv);
  glEnd();
  log_error("glLoadTransposeMatrixf inside glBegin/glEnd");
  return case_finish();
}
