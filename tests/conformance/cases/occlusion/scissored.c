/* The scissor test removes samples before they are counted. */
#define GL_GLEXT_PROTOTYPES
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  GLuint q;
  glGenQueries(1, &q);
  glEnable(GL_SCISSOR_TEST);
  glScissor(10, 20, 30, 15);
  glBeginQuery(GL_SAMPLES_PASSED, q);
  glColor3f(0.8f, 0.3f, 0.1f);
  glRectf(0, 0, 64, 64);
  glBegin(GL_TRIANGLES);
  glVertex2f(0, 0);
  glVertex2f(64, 0);
  glVertex2f(0, 64);
  glEnd();
  glEndQuery(GL_SAMPLES_PASSED);
  GLuint n = 0;
  glGetQueryObjectuiv(q, GL_QUERY_RESULT, &n);
  log_int("samples inside the 30x15 scissor box, two layers", (GLint)n);
  glScissor(0, 0, 0, 0);
  glBeginQuery(GL_SAMPLES_PASSED, q);
  glRectf(0, 0, 64, 64);
  glEndQuery(GL_SAMPLES_PASSED);
  glGetQueryObjectuiv(q, GL_QUERY_RESULT, &n);
  log_int("empty scissor box", (GLint)n);
  glDeleteQueries(1, &q);
  return case_finish();
}
