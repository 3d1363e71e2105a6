/* glTranslate, glRotate (non-unit axis), glScale, glMultMatrix, glLoadMatrix and their products. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  GLfloat m[16];
  glMatrixMode(GL_MODELVIEW);
  glTranslatef(1, 2, 3);
  glGetFloatv(GL_MODELVIEW_MATRIX, m);
  log_floats("translate", 16, m);
  glRotatef(90, 0, 0, 2);
  glGetFloatv(GL_MODELVIEW_MATRIX, m);
  log_floats("translate * rotate(90, z * 2)", 16, m);
  glScaled(2, 3, 4);
  glGetFloatv(GL_MODELVIEW_MATRIX, m);
  log_floats("... * scale", 16, m);
  static const GLdouble shear[16] = {1, 0, 0, 0, 0.5, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  glMultMatrixd(shear);
  glGetFloatv(GL_MODELVIEW_MATRIX, m);
  log_floats("... * shear", 16, m);
  static const GLfloat load[16] = {2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 0.5f, 0.25f, 0, 1};
  glLoadMatrixf(load);
  glRotatef(33, 1, 1, 1);
  GLdouble d[16];
  glGetDoublev(GL_MODELVIEW_MATRIX, d);
  log_doubles("load * rotate(33, 1 1 1)", 16, d);
  case_pixel_projection();
  glTranslatef(32, 32, 0);
  glRotatef(30, 0, 0, 1);
  glScalef(20, 10, 1);
  glMultMatrixd(shear);
  glColor3f(1, 0.8f, 0.2f);
  glRectf(-1, -1, 1, 1);
  return case_finish();
}
