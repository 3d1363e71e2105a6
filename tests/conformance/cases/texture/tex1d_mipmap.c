/* A mipmapped 1D texture (32 texels down to 1, each level its own colours) under
 * LINEAR_MIPMAP_LINEAR on quads compressing s more and more: lambda = log2(texels per pixel)
 * from ds/dx alone (GL 1.5 3.8.8). */
#include "tex_util.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 128, 40);
  tex_stage();
  static const GLubyte pal[6][3] = {{255, 0, 0},   {0, 255, 0},   {0, 0, 255},
                                    {255, 255, 0}, {0, 255, 255}, {255, 0, 255}};
  GLubyte line[32 * 4];
  for (int level = 0, n = 32; n >= 1; ++level, n /= 2) {
    for (int i = 0; i < n; ++i) {
      for (int c = 0; c < 3; ++c)
        line[4 * i + c] = (i & 1) ? (GLubyte)(pal[level][c] / 3) : pal[level][c];
      line[4 * i + 3] = 255;
    }
    glTexImage1D(GL_TEXTURE_1D, level, GL_RGBA, n, 0, GL_RGBA, GL_UNSIGNED_BYTE, line);
  }
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glEnable(GL_TEXTURE_1D);
  for (int k = 0; k < 5; ++k)
    tex_quad(0, 8.0f * (float)k, 128, 8.0f * (float)(k + 1), 0, 0, (float)(1 << k) * 1.5f, 1);
  log_error("after drawing");
  return case_finish();
}
