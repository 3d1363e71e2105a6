/* glPushMatrix/glPopMatrix around a tree of transforms: a little articulated arm. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  glTranslatef(10, 10, 0);
  for (int level = 0; level < 4; ++level) {
    glColor3f(1, (float)level / 3.0f, 0.2f);
    glRectf(0, -2, 14, 2);
    glPushMatrix();
    glTranslatef(14, 0, 0);
    glRotatef(-50, 0, 0, 1);
    glColor3f(0.3f, 0.6f, 1);
    glRectf(0, -1, 6, 1);
    glPopMatrix();
    glTranslatef(14, 0, 0);
    glRotatef(25, 0, 0, 1);
  }
  GLint depth;
  glGetIntegerv(GL_MODELVIEW_STACK_DEPTH, &depth);
  log_int("GL_MODELVIEW_STACK_DEPTH", depth);
  return case_finish();
}
