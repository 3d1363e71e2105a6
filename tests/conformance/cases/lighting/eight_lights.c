/* All eight lights at once: different colours, directional, positional and a spot. */
#include <math.h>
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_lighting_stage();

  static const GLfloat cols[8][4] = {
      {0.5f, 0, 0, 1},    {0, 0.5f, 0, 1},    {0, 0, 0.5f, 1},       {0.4f, 0.4f, 0, 1},
      {0, 0.4f, 0.4f, 1}, {0.4f, 0, 0.4f, 1}, {0.3f, 0.3f, 0.3f, 1}, {0.6f, 0.3f, 0.1f, 1}};
  GLfloat white[4] = {1, 1, 1, 1};
  glMaterialfv(GL_FRONT, GL_SPECULAR, white);
  glMaterialf(GL_FRONT, GL_SHININESS, 30);
  for (int i = 0; i < 8; ++i) {
    GLenum l = GL_LIGHT0 + (GLenum)i;
    float a = (float)i * 0.785398f;
    GLfloat pos[4] = {cosf(a), sinf(a), 0.8f, (GLfloat)(i & 1)};
    glEnable(l);
    glLightfv(l, GL_DIFFUSE, cols[i]);
    glLightfv(l, GL_SPECULAR, cols[i]);
    glLightfv(l, GL_POSITION, pos);
    if (i == 7) {
      GLfloat dir[3] = {-pos[0], -pos[1], -pos[2]};
      glLightfv(l, GL_SPOT_DIRECTION, dir);
      glLightf(l, GL_SPOT_CUTOFF, 40);
    }
  }
  case_sphere(40, 20);
  GLint n;
  glGetIntegerv(GL_MAX_LIGHTS, &n);
  log_int("GL_MAX_LIGHTS", n);
  glEnable(GL_LIGHT0 + 8);
  log_error("glEnable(GL_LIGHT0 + 8)");
  return case_finish();
}
