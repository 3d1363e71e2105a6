/* Different modes per face: front filled, back as lines (a strip of alternating windings). */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  glPolygonMode(GL_FRONT, GL_FILL);
  glPolygonMode(GL_BACK, GL_LINE);
  glBegin(GL_TRIANGLES);
  for (int i = 0; i < 4; ++i) {
    float x = 4.0f + (float)i * 15.0f;
    glColor3f(i & 1 ? 1.0f : 0.2f, 0.6f, i & 1 ? 0.2f : 1.0f);
    glVertex2f(x, 8);
    if (i & 1) {
      glVertex2f(x + 6, 56);
      glVertex2f(x + 12, 8);
    } else {
      glVertex2f(x + 12, 8);
      glVertex2f(x + 6, 56);
    }
  }
  glEnd();
  glPolygonMode(GL_FRONT, GL_TRIANGLES);
  log_error("glPolygonMode(GL_FRONT, GL_TRIANGLES)");
  return case_finish();
}
