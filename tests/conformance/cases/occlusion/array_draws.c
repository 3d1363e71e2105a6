/* One query counts over many primitives and draw calls: arrays, elements and immediate mode,
 * with back faces culled. */
#define GL_GLEXT_PROTOTYPES
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  GLfloat v[8][2];
  for (int i = 0; i < 8; ++i) {
    v[i][0] = (float)(i / 2) * 16;
    v[i][1] = (i & 1) ? 30.0f : 0.0f;
  }
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(2, GL_FLOAT, 0, v);
  GLuint q[2];
  glGenQueries(2, q);
  glBeginQuery(GL_SAMPLES_PASSED, q[0]);
  glColor3f(1, 0, 0);
  glDrawArrays(GL_QUAD_STRIP, 0, 8);
  static const GLubyte idx[] = {0, 2, 1};
  glTranslatef(0, 32, 0);
  glColor3f(0, 1, 0);
  glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_BYTE, idx);
  glRectf(50, 10, 60, 20);
  glEndQuery(GL_SAMPLES_PASSED);
  glEnable(GL_CULL_FACE);
  glBeginQuery(GL_SAMPLES_PASSED, q[1]);
  glColor3f(0, 0, 1);
  glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_BYTE, idx); /* clockwise: culled */
  glRectf(40, 10, 50, 20);
  glEndQuery(GL_SAMPLES_PASSED);
  GLuint n[2];
  glGetQueryObjectuiv(q[0], GL_QUERY_RESULT, &n[0]);
  glGetQueryObjectuiv(q[1], GL_QUERY_RESULT, &n[1]);
  log_int("strip + triangle + rect", (GLint)n[0]);
  log_int("culled triangle + rect", (GLint)n[1]);
  glDeleteQueries(2, q);
  return case_finish();
}
