/* glArrayElement inside glBegin/glEnd, mixed with immediate glColor calls. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  GLfloat v[8][2];
  for (int i = 0; i < 8; ++i) {
    v[i][0] = 4.0f + (float)(i / 2) * 16;
    v[i][1] = (i & 1) ? 60.0f : 4.0f;
  }
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(2, GL_FLOAT, 0, v);
  glBegin(GL_QUAD_STRIP);
  for (int i = 0; i < 8; ++i) {
    glColor3f((float)(i & 1), (float)(i & 2) / 2, (float)(i & 4) / 4);
    glArrayElement(i);
  }
  glEnd();
  return case_finish();
}
