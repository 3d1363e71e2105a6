/* Query object state: glIsQuery through a query's life, GL_CURRENT_QUERY, results kept per
 * object, and deleting the active query. */
#define GL_GLEXT_PROTOTYPES
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 32, 32);
  case_pixel_projection();
  GLint bits = 0, cur = -1;
  glGetQueryiv(GL_SAMPLES_PASSED, GL_QUERY_COUNTER_BITS, &bits);
  log_int("GL_QUERY_COUNTER_BITS >= 24", bits >= 24);
  glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, &cur);
  log_int("GL_CURRENT_QUERY initially", cur);
  GLuint q[3];
  glGenQueries(3, q);
  log_int("glIsQuery(generated)", glIsQuery(q[0]));
  log_int("glIsQuery(0)", glIsQuery(0));
  glBeginQuery(GL_SAMPLES_PASSED, q[0]);
  log_int("glIsQuery(active)", glIsQuery(q[0]));
  glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, &cur);
  log_int("GL_CURRENT_QUERY == q[0]", cur == (GLint)q[0]);
  glRectf(0, 0, 4, 4);
  glEndQuery(GL_SAMPLES_PASSED);
  glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, &cur);
  log_int("GL_CURRENT_QUERY after glEndQuery", cur);
  glBeginQuery(GL_SAMPLES_PASSED, q[1]);
  glRectf(0, 0, 8, 8);
  glEndQuery(GL_SAMPLES_PASSED);
  GLuint n[2];
  glGetQueryObjectuiv(q[0], GL_QUERY_RESULT, &n[0]);
  glGetQueryObjectuiv(q[1], GL_QUERY_RESULT, &n[1]);
  log_int("q[0] kept its count", (GLint)n[0]);
  log_int("q[1]", (GLint)n[1]);
  /* Reusing an object starts its count again. */
  glBeginQuery(GL_SAMPLES_PASSED, q[0]);
  glRectf(0, 0, 2, 3);
  glEndQuery(GL_SAMPLES_PASSED);
  glGetQueryObjectuiv(q[0], GL_QUERY_RESULT, &n[0]);
  log_int("q[0] reused", (GLint)n[0]);
  /* A name that did not come from glGenQueries. */
  glBeginQuery(GL_SAMPLES_PASSED, 500);
  log_error("glBeginQuery(500)");
  glEndQuery(GL_SAMPLES_PASSED);
  log_int("glIsQuery(500)", glIsQuery(500));
  /* Deleting the active query ends it. */
  glBeginQuery(GL_SAMPLES_PASSED, q[2]);
  glDeleteQueries(1, &q[2]);
  log_error("glDeleteQueries(active)");
  glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, &cur);
  log_int("GL_CURRENT_QUERY after deleting it", cur);
  log_int("glIsQuery(deleted)", glIsQuery(q[2]));
  glBeginQuery(GL_SAMPLES_PASSED, q[1]);
  log_error("glBeginQuery after the deletion");
  glEndQuery(GL_SAMPLES_PASSED);
  GLuint all[2] = {q[0], 500};
  glDeleteQueries(2, all);
  log_int("glIsQuery(q[0]) after delete", glIsQuery(q[0]));
  glDeleteQueries(1, &q[1]);
  log_error("after the deletes");
  return case_finish();
}
