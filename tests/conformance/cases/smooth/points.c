/* GL_POINT_SMOOTH with blending: points of sizes 1 to 12 at pixel centres and off-centre. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 128, 48);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_POINT_SMOOTH);
  glHint(GL_POINT_SMOOTH_HINT, GL_NICEST);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glColor3f(1, 0.9f, 0.3f);
  for (int i = 0; i < 8; ++i) {
    const float size = 1.5f * (float)(i + 1);
    glPointSize(size);
    glBegin(GL_POINTS);
    glVertex2f((float)i * 16 + 8.5f, 12.5f);
    glVertex2f((float)i * 16 + 8.2f, 34.7f);
    glEnd();
  }
  GLboolean on;
  glGetBooleanv(GL_POINT_SMOOTH, &on);
  log_int("GL_POINT_SMOOTH", on);
  GLint h;
  glGetIntegerv(GL_POINT_SMOOTH_HINT, &h);
  log_int("GL_POINT_SMOOTH_HINT", h);
  return case_finish();
}
