/* A 32-deep modelview stack, each level drawing a smaller rotated square; then popped back. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  GLint d;
  glGetIntegerv(GL_MAX_MODELVIEW_STACK_DEPTH, &d);
  glTranslatef(32, 32, 0);
  for (int i = 1; i < 32 && i < d; ++i) {
    glPushMatrix();
    glRotatef(7, 0, 0, 1);
    glScalef(0.93f, 0.93f, 1);
    glColor3f((float)(i & 1), (float)i / 31.0f, 1 - (float)i / 31.0f);
    glRectf(-30, -30, 30, 30);
  }
  GLint depth;
  glGetIntegerv(GL_MODELVIEW_STACK_DEPTH, &depth);
  log_int("GL_MODELVIEW_STACK_DEPTH", depth);
  for (int i = 1; i < 32 && i < d; ++i) glPopMatrix();
  glGetIntegerv(GL_MODELVIEW_STACK_DEPTH, &depth);
  log_int("after popping", depth);
  GLfloat m[16];
  glGetFloatv(GL_MODELVIEW_MATRIX, m);
  log_floats("GL_MODELVIEW_MATRIX", 16, m);
  return case_finish();
}
