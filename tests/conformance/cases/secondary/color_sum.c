/* glSecondaryColor3* with GL_COLOR_SUM (unlit): the secondary RGB is added to the primary
 * colour; without GL_COLOR_SUM it is not. */
#define GL_GLEXT_PROTOTYPES
#include "case.h"

#include <GL/glext.h>

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  glColor3f(0.5f, 0.1f, 0.2f);
  glSecondaryColor3f(0.25f, 0.5f, 0);
  glRectf(2, 2, 30, 30); /* colour sum off */
  glEnable(GL_COLOR_SUM);
  glRectf(34, 2, 62, 30);
  glBegin(GL_TRIANGLES);
  glSecondaryColor3ub(255, 0, 0);
  glVertex2f(2, 34);
  glSecondaryColor3ub(0, 255, 0);
  glVertex2f(62, 34);
  glSecondaryColor3s(0, 0, 32767);
  glVertex2f(32, 62);
  glEnd();
  GLfloat c[4];
  glGetFloatv(GL_CURRENT_SECONDARY_COLOR, c);
  log_floats("GL_CURRENT_SECONDARY_COLOR", 4, c);
  GLboolean on;
  glGetBooleanv(GL_COLOR_SUM, &on);
  log_int("GL_COLOR_SUM", on);
  GLubyte px[8];
  glReadPixels(10, 10, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
  glReadPixels(40, 10, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px + 4);
  log_bytes("off, on", 8, px);
  return case_finish();
}
