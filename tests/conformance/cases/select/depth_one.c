/* A hit at window depth 1.0 records 2^32 - 1 (GL 1.5 §5.2: depths scaled to [0, 2^32 - 1]). */
#include <stdio.h>

#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 16, 16);
  GLuint buf[16];
  glSelectBuffer(16, buf);
  glRenderMode(GL_SELECT);
  glInitNames();
  glPushName(1);
  glBegin(GL_POINTS);
  glVertex3f(0, 0, -1); /* window depth 0 */
  glEnd();
  glLoadName(2);
  glBegin(GL_POINTS);
  glVertex3f(0, 0, 1); /* window depth 1 */
  glVertex3f(0, 0, 0); /* 0.5 */
  glEnd();
  GLint hits = glRenderMode(GL_RENDER);
  log_int("hits", hits);
  char line[128];
  for (int i = 0; i < 2 && hits == 2; ++i) {
    snprintf(line, sizeof line, "count %u min %u max %u names %u", buf[4 * i], buf[4 * i + 1],
             buf[4 * i + 2], buf[4 * i + 3]);
    log_str("hit", line);
  }
  log_error("after selection");
  return case_finish();
}
