/* A mipmapped 3D texture (8x8x8 down to 1x1x1, each level one colour) under
 * LINEAR_MIPMAP_LINEAR on a receding quad whose r also changes: lambda includes dw (GL 1.5
 * eq. 3.20). Incomplete when a level's depth is wrong. */
#include "tex_util.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 96, 64);
  glClearColor(0.1f, 0.1f, 0.1f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  static const GLubyte pal[4][4] = {
      {255, 0, 0, 255}, {0, 255, 0, 255}, {0, 0, 255, 255}, {255, 255, 0, 255}};
  static GLubyte vol[8 * 8 * 8 * 4];
  for (int level = 0, n = 8; n >= 1; ++level, n /= 2) {
    for (int k = 0; k < n * n * n; ++k) {
      memcpy(vol + 4 * k, pal[level], 4);
      if (((k % n) + (k / n % n) + (k / (n * n))) & 1) vol[4 * k + 3] = 255, vol[4 * k] /= 2;
    }
    glTexImage3D(GL_TEXTURE_3D, level, GL_RGBA, n, n, n, 0, GL_RGBA, GL_UNSIGNED_BYTE, vol);
  }
  log_error("levels");
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glEnable(GL_TEXTURE_3D);
  glMatrixMode(GL_PROJECTION);
  glFrustum(-1, 1, -0.75, 0.75, 1, 60);
  glMatrixMode(GL_MODELVIEW);
  glBegin(GL_QUADS);
  glTexCoord3f(0, 0, 0);
  glVertex3f(-4, -1, -1.2f);
  glTexCoord3f(4, 0, 0);
  glVertex3f(4, -1, -1.2f);
  glTexCoord3f(4, 16, 3);
  glVertex3f(4, -1, -40);
  glTexCoord3f(0, 16, 3);
  glVertex3f(-4, -1, -40);
  glEnd();
  log_error("after drawing");
  return case_finish();
}
