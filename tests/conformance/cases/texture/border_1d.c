/* A 1D texture with a border (width 8 + 2): GL_CLAMP and GL_LINEAR over s -0.5..1.5 shows the
 * border texels, GL_CLAMP_TO_EDGE never reaches them (GL 1.5 3.8.7). */
#include "tex_util.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 96, 32);
  tex_stage();
  GLubyte line[10 * 4];
  for (int i = 0; i < 10; ++i) {
    line[4 * i] = (GLubyte)(i * 25);
    line[4 * i + 1] = (GLubyte)(255 - i * 25);
    line[4 * i + 2] = (i == 0 || i == 9) ? 255 : 0;
    line[4 * i + 3] = 255;
  }
  glTexImage1D(GL_TEXTURE_1D, 0, GL_RGB, 10, 1, GL_RGBA, GL_UNSIGNED_BYTE, line);
  log_error("glTexImage1D border 1");
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, GL_CLAMP);
  glEnable(GL_TEXTURE_1D);
  tex_quad(0, 16, 96, 32, -0.5f, 0, 1.5f, 1);
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  tex_quad(0, 0, 96, 16, -0.5f, 0, 1.5f, 1);
  GLubyte back[10 * 4];
  glGetTexImage(GL_TEXTURE_1D, 0, GL_RGBA, GL_UNSIGNED_BYTE, back);
  log_bytes("texels with border", 40, back);
  return case_finish();
}
