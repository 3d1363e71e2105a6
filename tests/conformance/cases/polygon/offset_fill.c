/* glPolygonOffset on GL_FILL lets a coplanar red quad win the depth test over blue. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-1, 1, -1, 1, 1, 10);
  glMatrixMode(GL_MODELVIEW);
  glTranslatef(0, 0, -3);
  glRotatef(60, 1, 0.3f, 0);
  glColor3f(0, 0, 1);
  glRectf(-1.5f, -1.5f, 1.5f, 1.5f);
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(-1, -2);
  glColor3f(1, 0, 0);
  glRectf(-1, -1, 1, 1);
  GLfloat f[2];
  glGetFloatv(GL_POLYGON_OFFSET_FACTOR, &f[0]);
  glGetFloatv(GL_POLYGON_OFFSET_UNITS, &f[1]);
  log_floats("GL_POLYGON_OFFSET_FACTOR, UNITS", 2, f);
  return case_finish();
}
