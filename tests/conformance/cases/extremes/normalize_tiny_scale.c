/* GL_NORMALIZE and GL_RESCALE_NORMAL under scales of 1e-6 and 1e6: lighting unchanged. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_lighting_stage();
  GLfloat pos[4] = {1, 1, 1, 0}, c[4] = {1, 0.8f, 0.5f, 1};
  glLightfv(GL_LIGHT0, GL_POSITION, pos);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, c);
  static const float scales[4] = {1e-6f, 1e6f, 1e-6f, 1e6f};
  for (int i = 0; i < 4; ++i) {
    glEnable(i < 2 ? GL_NORMALIZE : GL_RESCALE_NORMAL);
    glDisable(i < 2 ? GL_RESCALE_NORMAL : GL_NORMALIZE);
    glLoadIdentity();
    glTranslatef((i & 1) ? 0.6f : -0.6f, (i & 2) ? -0.6f : 0.6f, 0);
    glScalef(0.5f * scales[i], 0.5f * scales[i], 0.5f * scales[i]);
    glScalef(1 / scales[i], 1 / scales[i], 1 / scales[i]); /* geometry back to size 0.5 */
    glScalef(scales[i], scales[i], scales[i]);
    glScalef(1 / scales[i], 1 / scales[i], 1 / scales[i]);
    case_sphere(16, 10);
  }
  return case_finish();
}
