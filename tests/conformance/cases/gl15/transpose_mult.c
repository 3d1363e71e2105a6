/* glMultTransposeMatrixf/d multiply by the transpose, in lists as well, and the texture matrix
 * too (GL_TRANSPOSE_TEXTURE_MATRIX, GL_TRANSPOSE_COLOR_MATRIX is imaging and not asked). */
#define GL_GLEXT_PROTOTYPES
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  static const GLfloat shear[16] = {1, 0.5f, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  static const GLdouble move[16] = {1, 0, 0, 4, 0, 1, 0, 2, 0, 0, 1, 0, 0, 0, 0, 1};
  GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glMultTransposeMatrixd(move);
  glEndList();
  glMultTransposeMatrixf(shear);
  glCallList(list);
  GLfloat m[16];
  glGetFloatv(GL_MODELVIEW_MATRIX, m);
  log_floats("GL_MODELVIEW_MATRIX", 16, m);
  glColor3f(1, 1, 0);
  glRectf(4, 4, 30, 50);
  glMatrixMode(GL_TEXTURE);
  glMultTransposeMatrixf(shear);
  glGetFloatv(GL_TRANSPOSE_TEXTURE_MATRIX, m);
  log_floats("GL_TRANSPOSE_TEXTURE_MATRIX", 16, m);
  glMatrixMode(GL_MODELVIEW);
  glDeleteLists(list, 1);
  log_error("after the matrices");
  return case_finish();
}
