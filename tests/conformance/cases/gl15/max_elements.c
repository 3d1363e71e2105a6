/* GL_MAX_ELEMENTS_VERTICES / INDICES are advice only: a glDrawRangeElements past them still
 * draws everything. */
#define GL_GLEXT_PROTOTYPES
#include <stdlib.h>

#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  GLint maxv = 0, maxi = 0;
  glGetIntegerv(GL_MAX_ELEMENTS_VERTICES, &maxv);
  glGetIntegerv(GL_MAX_ELEMENTS_INDICES, &maxi);
  log_int("GL_MAX_ELEMENTS_VERTICES > 0", maxv > 0);
  log_int("GL_MAX_ELEMENTS_INDICES > 0", maxi > 0);
  /* More vertices and indices than either limit: a 64x64 grid of points, one per pixel. */
  int n = 64 * 64;
  int big = (maxv > maxi ? maxv : maxi) + 1;
  if (big < n) big = n;
  GLfloat* v = malloc(sizeof(GLfloat) * 2 * (size_t)big);
  GLuint* idx = malloc(sizeof(GLuint) * (size_t)big);
  for (int i = 0; i < big; ++i) {
    v[2 * i] = (float)(i % 64) + 0.5f;
    v[2 * i + 1] = (float)((i / 64) % 64) + 0.5f;
    idx[i] = (GLuint)i;
  }
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(2, GL_FLOAT, 0, v);
  glColor3f(0.5f, 1, 0.5f);
  glDrawRangeElements(GL_POINTS, 0, (GLuint)big - 1, big, GL_UNSIGNED_INT, idx);
  log_error("glDrawRangeElements past the limits");
  free(v);
  free(idx);
  return case_finish();
}
