/* A struct-of-vertices array with byte strides for position, colour (shorts) and normal. */
#include <math.h>
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_unit_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  struct vert {
    GLshort col[4];
    GLfloat n[3];
    GLdouble pos[3];
  } vs[6];
  for (int i = 0; i < 6; ++i) {
    float a = (float)i * 1.0471976f;
    vs[i].col[0] = (GLshort)(32767 * (i & 1));
    vs[i].col[1] = (GLshort)(16000 * (i % 3));
    vs[i].col[2] = 32767;
    vs[i].col[3] = 32767;
    vs[i].n[0] = 0;
    vs[i].n[1] = 0;
    vs[i].n[2] = 1;
    vs[i].pos[0] = cos(a);
    vs[i].pos[1] = sin(a);
    vs[i].pos[2] = 0;
  }
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  glVertexPointer(3, GL_DOUBLE, sizeof(struct vert), vs[0].pos);
  glColorPointer(4, GL_SHORT, sizeof(struct vert), vs[0].col);
  glNormalPointer(GL_FLOAT, sizeof(struct vert), vs[0].n);
  glDrawArrays(GL_POLYGON, 0, 6);
  GLint stride;
  glGetIntegerv(GL_VERTEX_ARRAY_STRIDE, &stride);
  log_int("GL_VERTEX_ARRAY_STRIDE is sizeof(struct vert)", stride == (GLint)sizeof(struct vert));
  GLvoid* p;
  glGetPointerv(GL_COLOR_ARRAY_POINTER, &p);
  log_int("GL_COLOR_ARRAY_POINTER", p == (GLvoid*)vs[0].col);
  return case_finish();
}
