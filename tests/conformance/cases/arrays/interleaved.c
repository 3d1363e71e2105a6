/* glInterleavedArrays in GL_C4UB_V2F, GL_C3F_V3F and GL_N3F_V3F (lit) formats. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_unit_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  static const struct {
    GLubyte c[4];
    GLfloat v[2];
  } a[3] = {{{255, 0, 0, 255}, {-1, 0.1f}},
            {{0, 255, 0, 255}, {-0.1f, 0.1f}},
            {{0, 0, 255, 255}, {-0.55f, 1}}};
  glInterleavedArrays(GL_C4UB_V2F, 0, a);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  static const GLfloat b[3][6] = {
      {1, 1, 0, 0.1f, 0.1f, 0}, {0, 1, 1, 1, 0.1f, 0}, {1, 0, 1, 0.55f, 1, 0}};
  glInterleavedArrays(GL_C3F_V3F, 0, b);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  static const GLfloat n[3][6] = {
      {-0.6f, 0, 0.8f, -0.8f, -1, 0}, {0.6f, 0, 0.8f, 0.8f, -1, 0}, {0, 0.6f, 0.8f, 0, -0.1f, 0}};
  GLfloat pos[4] = {0.5f, 0.5f, 1, 0};
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glLightfv(GL_LIGHT0, GL_POSITION, pos);
  glInterleavedArrays(GL_N3F_V3F, 0, n);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  log_int("glIsEnabled(GL_COLOR_ARRAY) after N3F_V3F", glIsEnabled(GL_COLOR_ARRAY));
  log_int("glIsEnabled(GL_NORMAL_ARRAY)", glIsEnabled(GL_NORMAL_ARRAY));
  return case_finish();
}
