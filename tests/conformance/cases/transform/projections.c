/* glFrustum and glOrtho matrices, and drawing through an off-centre frustum. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  GLfloat m[16];
  glMatrixMode(GL_PROJECTION);
  glFrustum(-1, 2, -0.5, 1.5, 1, 7);
  glGetFloatv(GL_PROJECTION_MATRIX, m);
  log_floats("glFrustum(-1, 2, -0.5, 1.5, 1, 7)", 16, m);
  glLoadIdentity();
  glOrtho(-3, 1, -2, 6, 0.5, 9);
  glGetFloatv(GL_PROJECTION_MATRIX, m);
  log_floats("glOrtho(-3, 1, -2, 6, 0.5, 9)", 16, m);
  glLoadIdentity();
  glFrustum(-0.2, 1, -0.3, 0.8, 1, 7);
  glMatrixMode(GL_MODELVIEW);
  glTranslatef(0, 0, -3);
  glRotatef(40, 1, 1, 0);
  glEnable(GL_DEPTH_TEST);
  for (int f = 0; f < 6; ++f) { /* a cube, one colour a face */
    glPushMatrix();
    if (f < 4)
      glRotatef(90.0f * (float)f, 0, 1, 0);
    else
      glRotatef(f == 4 ? 90.0f : -90.0f, 1, 0, 0);
    glColor3f((float)(f & 1), (float)((f >> 1) & 1), f >= 4 ? 1.0f : 0.3f);
    glBegin(GL_QUADS);
    glVertex3f(-1, -1, 1);
    glVertex3f(1, -1, 1);
    glVertex3f(1, 1, 1);
    glVertex3f(-1, 1, 1);
    glEnd();
    glPopMatrix();
  }
  return case_finish();
}
