/* A 3D texture (GL 1.2) of 4 differently coloured 8x8 slices under GL_LINEAR: quads at r from
 * 0 to 1 blend neighbouring slices (trilinear within one level), with REPEAT on r on the left
 * and CLAMP_TO_EDGE on the right (GL 1.5 3.8.8). */
#include "tex_util.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 128, 64);
  tex_stage();
  static GLubyte vol[4 * 8 * 8 * 4];
  static const GLubyte base[4][3] = {{255, 0, 0}, {0, 255, 0}, {0, 0, 255}, {255, 255, 255}};
  for (int k = 0; k < 4; ++k)
    for (int j = 0; j < 8; ++j)
      for (int i = 0; i < 8; ++i) {
        GLubyte* t = vol + 4 * ((k * 8 + j) * 8 + i);
        const int dark = ((i / 2 + j / 2) & 1) ? 0 : 60;
        for (int c = 0; c < 3; ++c) t[c] = (GLubyte)(base[k][c] > dark ? base[k][c] - dark : 0);
        t[3] = 255;
      }
  glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 8, 8, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, vol);
  log_error("glTexImage3D");
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glEnable(GL_TEXTURE_3D);
  for (int half = 0; half < 2; ++half) {
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, half ? GL_CLAMP_TO_EDGE : GL_REPEAT);
    for (int k = 0; k < 8; ++k) {
      const float r = (float)k / 7.0f, x = 64.0f * (float)half + 16.0f * (float)(k % 4);
      const float y = k < 4 ? 32.0f : 0.0f;
      tex_quad_r(x, y, x + 16, y + 32, r, r);
    }
  }
  GLint v[3];
  glGetTexLevelParameteriv(GL_TEXTURE_3D, 0, GL_TEXTURE_DEPTH, &v[0]);
  glGetTexParameteriv(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, &v[1]);
  glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &v[2]);
  log_ints("depth wrap_r", 2, v);
  log_int("max 3D size at least 16", v[2] >= 16);
  return case_finish();
}
