/* GL_GENERATE_MIPMAP (GL 1.4 3.8.8): with the parameter on, glTexImage2D and glTexSubImage2D
 * of the base level rebuild levels 1..q; a floor under LINEAR_MIPMAP_LINEAR shows them, and the
 * 1x1 level is read back. */
#include "tex_util.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 128, 96);
  glClearColor(0.1f, 0.1f, 0.1f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
  glHint(GL_GENERATE_MIPMAP_HINT, GL_NICEST);
  static GLubyte img[64 * 64 * 4];
  const GLubyte a[4] = {255, 60, 0, 255}, b[4] = {0, 80, 255, 255};
  tex_checker(img, 64, 8, a, b);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 64, 64, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
  const GLubyte c[4] = {255, 255, 255, 255}, e[4] = {0, 0, 0, 255};
  tex_checker(img, 32, 2, c, e);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 32, 32, GL_RGBA, GL_UNSIGNED_BYTE, img);
  log_error("uploads");
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glEnable(GL_TEXTURE_2D);
  tex_floor(6);
  GLint v[2];
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 6, GL_TEXTURE_WIDTH, &v[0]);
  glGetTexParameteriv(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, &v[1]);
  log_ints("level 6 width, GENERATE_MIPMAP", 2, v);
  GLubyte one[4], four[16 * 4];
  glGetTexImage(GL_TEXTURE_2D, 6, GL_RGBA, GL_UNSIGNED_BYTE, one);
  log_bytes("level 6", 4, one);
  glGetTexImage(GL_TEXTURE_2D, 4, GL_RGBA, GL_UNSIGNED_BYTE, four);
  log_bytes("level 4", 64, four);
  return case_finish();
}
