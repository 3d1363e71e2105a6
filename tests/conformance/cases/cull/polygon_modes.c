/* Culling happens before polygon mode: culled faces draw no outline or points either. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_CULL_FACE);
  glPolygonMode(GL_FRONT, GL_LINE);
  glPolygonMode(GL_BACK, GL_POINT);
  for (int k = 0; k < 2; ++k) {
    glCullFace(k ? GL_FRONT : GL_BACK);
    float y = k ? 34.0f : 2.0f;
    glColor3f(1, 1, 1);
    glBegin(GL_QUADS);
    glVertex2f(4, y);
    glVertex2f(28, y);
    glVertex2f(28, y + 26);
    glVertex2f(4, y + 26);
    glVertex2f(36, y);
    glVertex2f(36, y + 26);
    glVertex2f(60, y + 26);
    glVertex2f(60, y);
    glEnd();
  }
  return case_finish();
}
