/* Polygon stipple removes fragments before they are counted; a smooth-shaded triangle counts
 * the pixels whose centres it covers. */
#define GL_GLEXT_PROTOTYPES
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  GLubyte pattern[128];
  for (int i = 0; i < 128; ++i) pattern[i] = (i / 4) % 2 ? 0xF0 : 0x55;
  GLuint q[2];
  glGenQueries(2, q);
  glPolygonStipple(pattern);
  glEnable(GL_POLYGON_STIPPLE);
  glBeginQuery(GL_SAMPLES_PASSED, q[0]);
  glColor3f(1, 1, 1);
  glRectf(0, 0, 32, 32);
  glEndQuery(GL_SAMPLES_PASSED);
  glDisable(GL_POLYGON_STIPPLE);
  glShadeModel(GL_SMOOTH);
  glBeginQuery(GL_SAMPLES_PASSED, q[1]);
  glBegin(GL_TRIANGLES);
  glColor3f(1, 0, 0);
  glVertex2f(34, 2);
  glColor3f(0, 1, 0);
  glVertex2f(62, 10);
  glColor3f(0, 0, 1);
  glVertex2f(40, 62);
  glEnd();
  glEndQuery(GL_SAMPLES_PASSED);
  GLuint n[2];
  glGetQueryObjectuiv(q[0], GL_QUERY_RESULT, &n[0]);
  glGetQueryObjectuiv(q[1], GL_QUERY_RESULT, &n[1]);
  log_int("stippled 32x32 rectangle", (GLint)n[0]);
  log_int("triangle", (GLint)n[1]);
  glDeleteQueries(2, q);
  return case_finish();
}
