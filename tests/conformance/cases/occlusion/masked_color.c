/* Colour and depth writes masked off do not change the count: samples that pass the tests are
 * counted whether or not anything is written. */
#define GL_GLEXT_PROTOTYPES
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glColor3f(0, 0.6f, 0.9f);
  glRectf(0, 0, 32, 64);
  GLuint q[2];
  glGenQueries(2, q);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  glDepthMask(GL_FALSE);
  glBeginQuery(GL_SAMPLES_PASSED, q[0]);
  glRectf(16, 16, 48, 48); /* at the same depth: GL_LESS fails where the first rect is */
  glEndQuery(GL_SAMPLES_PASSED);
  glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE);
  glDepthFunc(GL_LEQUAL);
  glBeginQuery(GL_SAMPLES_PASSED, q[1]);
  glColor3f(1, 1, 1);
  glRectf(16, 16, 48, 48);
  glEndQuery(GL_SAMPLES_PASSED);
  GLuint n[2];
  glGetQueryObjectuiv(q[0], GL_QUERY_RESULT, &n[0]);
  glGetQueryObjectuiv(q[1], GL_QUERY_RESULT, &n[1]);
  log_int("all colour masked, GL_LESS", (GLint)n[0]);
  log_int("red and blue only, GL_LEQUAL", (GLint)n[1]);
  glDeleteQueries(2, q);
  return case_finish();
}
