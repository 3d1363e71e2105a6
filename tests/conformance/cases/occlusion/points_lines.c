/* Points and lines are counted like polygons: one sample per fragment that passes. */
#define GL_GLEXT_PROTOTYPES
#include "case.h"

static GLint counted(GLuint q, GLenum mode, const GLfloat* v, int n) {
  glBeginQuery(GL_SAMPLES_PASSED, q);
  glBegin(mode);
  for (int i = 0; i < n; ++i) glVertex2f(v[2 * i], v[2 * i + 1]);
  glEnd();
  glEndQuery(GL_SAMPLES_PASSED);
  GLint r = -1;
  glGetQueryObjectiv(q, GL_QUERY_RESULT, &r);
  return r;
}

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  GLuint q;
  glGenQueries(1, &q);
  static const GLfloat pts[] = {4.5f, 4.5f, 10.5f, 4.5f, 16.5f, 4.5f, 100, 100};
  log_int("three points inside, one outside", counted(q, GL_POINTS, pts, 4));
  glPointSize(4);
  static const GLfloat big[] = {32, 8};
  log_int("one 4x4 point", counted(q, GL_POINTS, big, 1));
  static const GLfloat hline[] = {2.5f, 20.5f, 42.5f, 20.5f};
  log_int("horizontal line 40 pixels", counted(q, GL_LINES, hline, 2));
  static const GLfloat vline[] = {50.5f, 10.5f, 50.5f, 60.5f};
  log_int("vertical line 50 pixels", counted(q, GL_LINES, vline, 2));
  glLineWidth(3);
  static const GLfloat wide[] = {4.5f, 40.5f, 24.5f, 40.5f};
  log_int("horizontal line width 3", counted(q, GL_LINES, wide, 2));
  glDeleteQueries(1, &q);
  return case_finish();
}
