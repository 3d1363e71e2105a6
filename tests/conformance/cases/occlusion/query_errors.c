/* The errors of the query commands (GL 1.5 §4.1.6, §6.1.12). */
#define GL_GLEXT_PROTOTYPES
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 8, 8);
  GLuint q[2];
  GLint v = -7;
  GLuint u = 7;
  glGenQueries(-1, q);
  log_error("glGenQueries(-1)");
  glDeleteQueries(-1, q);
  log_error("glDeleteQueries(-1)");
  glGenQueries(2, q);
  glBeginQuery(GL_SAMPLES_PASSED, 0);
  log_error("glBeginQuery(id 0)");
  glBeginQuery(GL_TEXTURE_2D, q[0]);
  log_error("glBeginQuery(GL_TEXTURE_2D)");
  glEndQuery(GL_SAMPLES_PASSED);
  log_error("glEndQuery with no active query");
  glGetQueryObjectiv(q[0], GL_QUERY_RESULT, &v);
  log_error("glGetQueryObjectiv of a name never begun");
  glGetQueryObjectiv(0, GL_QUERY_RESULT, &v);
  log_error("glGetQueryObjectiv(0)");
  glBeginQuery(GL_SAMPLES_PASSED, q[0]);
  log_error("glBeginQuery(q[0])");
  glBeginQuery(GL_SAMPLES_PASSED, q[1]);
  log_error("glBeginQuery while another is active");
  glBeginQuery(GL_SAMPLES_PASSED, q[0]);
  log_error("glBeginQuery of the active query");
  glGetQueryObjectuiv(q[0], GL_QUERY_RESULT, &u);
  log_error("glGetQueryObjectuiv of the active query");
  glGetQueryObjectuiv(q[0], GL_QUERY_RESULT_AVAILABLE, &u);
  log_error("glGetQueryObjectuiv(AVAILABLE) of the active query");
  glEndQuery(GL_TEXTURE_2D);
  log_error("glEndQuery(GL_TEXTURE_2D)");
  glBegin(GL_POINTS);
  glEndQuery(GL_SAMPLES_PASSED);
  glEnd();
  log_error("glEndQuery inside glBegin/glEnd");
  glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, &v);
  log_int("GL_CURRENT_QUERY is still q[0]", v == (GLint)q[0]);
  glEndQuery(GL_SAMPLES_PASSED);
  log_error("glEndQuery");
  glGetQueryObjectiv(q[0], GL_TEXTURE_2D, &v);
  log_error("glGetQueryObjectiv(pname GL_TEXTURE_2D)");
  glGetQueryiv(GL_TEXTURE_2D, GL_CURRENT_QUERY, &v);
  log_error("glGetQueryiv(GL_TEXTURE_2D)");
  glGetQueryiv(GL_SAMPLES_PASSED, GL_QUERY_RESULT, &v);
  log_error("glGetQueryiv(pname GL_QUERY_RESULT)");
  log_int("v unchanged by the failed queries", v == -7 || v == (GLint)q[0]);
  glDeleteQueries(2, q);
  return case_finish();
}
