/* Aliased points of sizes 1 to 8 at pixel centres and at half-pixel offsets. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 128, 64);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  for (int i = 0; i < 8; ++i) {
    glPointSize((float)(i + 1));
    glBegin(GL_POINTS);
    glColor3f(1, 1, 1);
    glVertex2f(6.5f + (float)i * 15, 16.5f);
    glColor3f(1, 0.5f, 0);
    glVertex2f(6.0f + (float)i * 15, 46.0f);
    glEnd();
  }
  GLfloat s;
  glGetFloatv(GL_POINT_SIZE, &s);
  log_float("GL_POINT_SIZE", s);
  glPointSize(-1);
  log_error("glPointSize(-1)");
  return case_finish();
}
