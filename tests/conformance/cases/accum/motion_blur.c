/* Motion blur by accumulation: eight frames of a moving triangle averaged with
 * GL_ACCUM 1/8 and returned; the scissor limits the last RETURN. */
#include "case.h"

int main(int argc, char** argv) {
  case_init_ext(argc, argv, 96, 64, OSMESA_RGBA, GL_UNSIGNED_BYTE, 0, 0, 16);
  case_pixel_projection();
  glClear(GL_ACCUM_BUFFER_BIT);
  for (int f = 0; f < 8; ++f) {
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0.5f, 0.1f);
    glVertex2f(8.0f + (float)f * 6, 8);
    glColor3f(0.1f, 0.5f, 1);
    glVertex2f(40.0f + (float)f * 6, 8);
    glColor3f(0.5f, 1, 0.3f);
    glVertex2f(24.0f + (float)f * 6, 56);
    glEnd();
    glAccum(f == 0 ? GL_LOAD : GL_ACCUM, 0.125f);
  }
  glClear(GL_COLOR_BUFFER_BIT);
  glAccum(GL_RETURN, 1.0f);
  glEnable(GL_SCISSOR_TEST);
  glScissor(0, 0, 48, 32);
  glAccum(GL_RETURN, 2.0f);
  glDisable(GL_SCISSOR_TEST);
  return case_finish();
}
