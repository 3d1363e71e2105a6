/* GL_SAMPLES_PASSED of axis-aligned rectangles: exactly the pixels covered. */
#define GL_GLEXT_PROTOTYPES
#include "case.h"

static GLuint count_rect(GLuint q, float x0, float y0, float x1, float y1) {
  glBeginQuery(GL_SAMPLES_PASSED, q);
  glRectf(x0, y0, x1, y1);
  glEndQuery(GL_SAMPLES_PASSED);
  GLuint n = 0;
  glGetQueryObjectuiv(q, GL_QUERY_RESULT, &n);
  return n;
}

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  GLuint q[3];
  glGenQueries(3, q);
  glColor3f(1, 0, 0);
  log_int("10x10 rectangle", (GLint)count_rect(q[0], 2, 2, 12, 12));
  glColor3f(0, 1, 0);
  log_int("20x5 rectangle at half-pixel edges", (GLint)count_rect(q[1], 20.5f, 2.5f, 40.5f, 7.5f));
  glColor3f(0, 0, 1);
  log_int("rectangle half outside the buffer", (GLint)count_rect(q[2], 50, 50, 80, 80));
  log_int("empty rectangle", (GLint)count_rect(q[0], 30, 30, 30, 40));
  GLint avail = 0;
  glGetQueryObjectiv(q[1], GL_QUERY_RESULT_AVAILABLE, &avail);
  log_int("GL_QUERY_RESULT_AVAILABLE", avail);
  GLint n = 0;
  glGetQueryObjectiv(q[1], GL_QUERY_RESULT, &n);
  log_int("q[1] result again (iv)", n);
  log_error("after the queries");
  glDeleteQueries(3, q);
  return case_finish();
}
