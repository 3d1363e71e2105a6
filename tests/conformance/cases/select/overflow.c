/* Selection overflow: a buffer of 7 values holds one record of four names (7 values) but not
 * the next; glRenderMode returns -1 and nothing is written past the buffer's end. */
#include <stdio.h>

#include "case.h"

static void triangle(void) {
  glBegin(GL_TRIANGLES);
  glVertex2f(-0.5f, -0.5f);
  glVertex2f(0.5f, -0.5f);
  glVertex2f(0.0f, 0.5f);
  glEnd();
}

static void log_buffer(const char* what, int n, const GLuint* buf) {
  char line[512];
  int k = 0;
  for (int i = 0; i < n; ++i) k += snprintf(line + k, sizeof line - (size_t)k, " %u", buf[i]);
  log_str(what, line);
}

int main(int argc, char** argv) {
  case_init(argc, argv, 16, 16);
  GLuint buf[16];
  for (int i = 0; i < 16; ++i) buf[i] = 0xDEADBEEFu;
  glSelectBuffer(7, buf);
  glRenderMode(GL_SELECT);
  glInitNames();
  glPushName(1);
  glPushName(2);
  glPushName(3);
  glPushName(4);
  triangle();
  glLoadName(5); /* writes the first record: 4 names + 3 = 7 values */
  triangle();
  glPopName(); /* the second record does not fit */
  triangle();
  log_int("glRenderMode(GL_RENDER) after overflow", glRenderMode(GL_RENDER));
  log_buffer("buffer (7 values, then untouched sentinels)", 16, buf);
  /* A record that fits exactly reports its hit. */
  for (int i = 0; i < 16; ++i) buf[i] = 0xDEADBEEFu;
  glSelectBuffer(4, buf);
  glRenderMode(GL_SELECT);
  glInitNames();
  glPushName(9);
  triangle();
  log_int("glRenderMode(GL_RENDER), one record of 4 values in 4", glRenderMode(GL_RENDER));
  log_buffer("buffer", 6, buf);
  log_error("after overflow");
  return case_finish();
}
