/* Lit triangles whose normals come from an array buffer (floats) and a second one (bytes). */
#define GL_GLEXT_PROTOTYPES
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_unit_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  static const GLfloat pos[4] = {0.3f, 0.4f, 1, 0};
  glLightfv(GL_LIGHT0, GL_POSITION, pos);
  static const GLfloat v[] = {-1, -1, 0, 0, -1, 0, -0.5f, 1, 0, 0, -1, 0, 1, -1, 0, 0.5f, 1, 0};
  static const GLfloat nf[] = {-0.8f, 0, 0.6f, 0.8f, 0, 0.6f, 0, 0.8f, 0.6f};
  /* Normals of elements 3..5; elements 0..2 are unused padding. */
  static const GLbyte nb[] = {0, 0,    127, 0,   0, 127, 0,   0,  127,
                              0, -100, 80,  100, 0, 80,  -60, 60, 100};
  GLuint buf[3];
  glGenBuffers(3, buf);
  glBindBuffer(GL_ARRAY_BUFFER, buf[0]);
  glBufferData(GL_ARRAY_BUFFER, sizeof v, v, GL_STATIC_DRAW);
  glVertexPointer(3, GL_FLOAT, 0, 0);
  glBindBuffer(GL_ARRAY_BUFFER, buf[1]);
  glBufferData(GL_ARRAY_BUFFER, sizeof nf, nf, GL_STATIC_DRAW);
  glNormalPointer(GL_FLOAT, 0, 0);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindBuffer(GL_ARRAY_BUFFER, buf[2]);
  glBufferData(GL_ARRAY_BUFFER, sizeof nb, nb, GL_STATIC_DRAW);
  glNormalPointer(GL_BYTE, 0, 0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glDrawArrays(GL_TRIANGLES, 3, 3);
  log_error("after the draws");
  GLint b;
  glGetIntegerv(GL_NORMAL_ARRAY_BUFFER_BINDING, &b);
  log_int("GL_NORMAL_ARRAY_BUFFER_BINDING == buf[2]", b == (GLint)buf[2]);
  glDeleteBuffers(3, buf);
  return case_finish();
}
