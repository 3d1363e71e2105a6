/* Feedback colours are the colours after lighting: a triangle in GL_3D_COLOR unlit, lit, and
 * lit with colour material (flat_color tests flat shading). */
#include "case.h"

static void triangle(void) {
  glBegin(GL_TRIANGLES);
  glNormal3f(0, 0, 1);
  glColor3f(1, 0, 0);
  glVertex3f(-0.5f, -0.5f, 0);
  glNormal3f(0.6f, 0, 0.8f);
  glColor3f(0, 1, 0);
  glVertex3f(0.5f, -0.5f, 0);
  glNormal3f(0, 0.6f, 0.8f);
  glColor3f(0, 0, 1);
  glVertex3f(0, 0.5f, 0);
  glEnd();
}

int main(int argc, char** argv) {
  case_init(argc, argv, 32, 32);
  GLfloat buf[128];
  glFeedbackBuffer(128, GL_3D_COLOR, buf);
  glRenderMode(GL_FEEDBACK);
  triangle(); /* unlit: the vertex colours */
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  GLfloat pos[4] = {0, 0, 1, 0};
  glLightfv(GL_LIGHT0, GL_POSITION, pos);
  triangle(); /* lit: material defaults, white light */
  glEnable(GL_COLOR_MATERIAL);
  triangle(); /* the colours as ambient and diffuse */
  GLint n = glRenderMode(GL_RENDER);
  log_int("glRenderMode(GL_RENDER)", n);
  for (int i = 0; i + 23 <= n; i += 23) log_floats("GL_POLYGON_TOKEN", 23, buf + i);
  log_error("after feedback");
  return case_finish();
}
