/* Reading back what was drawn: a smooth ramp read as RGBA bytes matches the buffer. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 32, 4);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  glBegin(GL_QUADS);
  glColor3f(0, 0, 0);
  glVertex2f(0, 0);
  glColor3f(1, 0, 0);
  glVertex2f(32, 0);
  glColor3f(1, 1, 0);
  glVertex2f(32, 4);
  glColor3f(0, 1, 0);
  glVertex2f(0, 4);
  glEnd();
  GLubyte row[32 * 4];
  glReadPixels(0, 1, 32, 1, GL_RGBA, GL_UNSIGNED_BYTE, row);
  GLubyte r[32];
  for (int i = 0; i < 32; ++i) r[i] = row[i * 4];
  log_bytes("red along row 1", 32, r);
  glFinish(); /* the user's buffer holds the image after glFinish */
  const GLubyte* buf = case_buffer();
  int same = 1;
  for (int i = 0; i < 32 * 4; ++i) same &= buf[32 * 4 + i] == row[i];
  log_int("read-back equals the buffer", same);
  return case_finish();
}
