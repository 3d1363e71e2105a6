/* glReadPixels(GL_DEPTH_COMPONENT) as float and unsigned int of a depth ramp. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  glMatrixMode(GL_PROJECTION);
  glOrtho(0, 64, 0, 64, -1, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glColor3f(1, 1, 1);
  glBegin(GL_QUADS);
  glVertex3f(0, 0, 1);
  glVertex3f(64, 0, 1);
  glVertex3f(64, 64, -1);
  glVertex3f(0, 64, -1);
  glEnd();
  GLfloat d[8];
  for (int i = 0; i < 8; ++i) glReadPixels(5, i * 9, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &d[i]);
  log_floats("depth at y = 0, 9, .. 63 (float)", 8, d);
  GLuint u[2];
  glReadPixels(5, 0, 2, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, u);
  log_ints("depth at y = 0 (unsigned int >> 8)", 2,
           (GLint[2]){(GLint)(u[0] >> 8), (GLint)(u[1] >> 8)});
  GLushort s[2];
  glReadPixels(5, 63, 2, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT, s);
  log_ints("depth at y = 63 (unsigned short)", 2, (GLint[2]){s[0], s[1]});
  return case_finish();
}
