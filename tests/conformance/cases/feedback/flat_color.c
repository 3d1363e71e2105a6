/* Flat shading replaces every vertex colour by the provoking vertex's before clipping
 * (GL 1.5 §2.14.7), so feedback reports it on each vertex of a triangle and a line (the last
 * vertex provokes both). */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 32, 32);
  case_pixel_projection();
  GLfloat buf[256];
  glFeedbackBuffer(256, GL_3D_COLOR, buf);
  glShadeModel(GL_FLAT);
  glRenderMode(GL_FEEDBACK);
  glBegin(GL_TRIANGLES);
  glColor3f(1, 0, 0);
  glVertex2f(2, 2);
  glColor3f(0, 1, 0);
  glVertex2f(12, 2);
  glColor3f(0, 0, 1);
  glVertex2f(2, 12);
  glEnd();
  glBegin(GL_LINES);
  glColor3f(1, 1, 0);
  glVertex2f(2, 20);
  glColor3f(0, 1, 1);
  glVertex2f(20, 20);
  glEnd();
  GLint n = glRenderMode(GL_RENDER);
  log_int("glRenderMode(GL_RENDER)", n);
  if (n >= 23) log_floats("GL_POLYGON_TOKEN", 23, buf);
  if (n >= 38) log_floats("line token", 15, buf + 23);
  log_error("after feedback");
  return case_finish();
}
