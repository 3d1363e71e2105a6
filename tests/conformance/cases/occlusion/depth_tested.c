/* Samples passed with the depth test: a quad behind an earlier one counts only its visible
 * part, one in front counts fully, and the counts follow the depth function. */
#define GL_GLEXT_PROTOTYPES
#include "case.h"

static GLint counted(GLuint q, float x0, float y0, float x1, float y1, float z) {
  glBeginQuery(GL_SAMPLES_PASSED, q);
  glBegin(GL_QUADS);
  glVertex3f(x0, y0, z);
  glVertex3f(x1, y0, z);
  glVertex3f(x1, y1, z);
  glVertex3f(x0, y1, z);
  glEnd();
  glEndQuery(GL_SAMPLES_PASSED);
  GLint n = -1;
  glGetQueryObjectiv(q, GL_QUERY_RESULT, &n);
  return n;
}

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  glMatrixMode(GL_PROJECTION);
  glOrtho(0, 64, 0, 64, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  GLuint q;
  glGenQueries(1, &q);
  glColor3f(1, 0, 0);
  log_int("first quad 32x32", counted(q, 8, 8, 40, 40, 0));
  glColor3f(0, 1, 0);
  log_int("quad behind, overlapping 16x16", counted(q, 24, 24, 56, 56, -0.5f));
  glColor3f(0, 0, 1);
  log_int("quad in front 16x8", counted(q, 16, 30, 32, 38, 0.5f));
  glDepthFunc(GL_GREATER);
  glColor3f(1, 1, 0);
  log_int("GL_GREATER quad over everything", counted(q, 0, 0, 64, 64, 0.25f));
  glDepthFunc(GL_NEVER);
  log_int("GL_NEVER", counted(q, 0, 0, 64, 64, 0));
  glDepthFunc(GL_LESS);
  glDisable(GL_DEPTH_TEST);
  log_int("depth test off, 8x8", counted(q, 0, 56, 8, 64, 0.9f));
  glDeleteQueries(1, &q);
  return case_finish();
}
