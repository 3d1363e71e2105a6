/* glGetTexLevelParameter of a mipmap chain, of an undefined level, of 1D/3D/cube faces and
 * the errors of bad targets, levels and pnames (GL 1.5 6.1.3, table 6.20). */
#include <stdio.h>

#include "tex_util.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 16, 16);
  static GLubyte img[32 * 16 * 4];
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB5, 32, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
  glTexImage2D(GL_TEXTURE_2D, 1, GL_RGB5, 16, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
  glTexImage2D(GL_TEXTURE_2D, 3, GL_LUMINANCE, 4, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
  for (int level = 0; level < 5; ++level) {
    GLint v[5];
    glGetTexLevelParameteriv(GL_TEXTURE_2D, level, GL_TEXTURE_WIDTH, &v[0]);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, level, GL_TEXTURE_HEIGHT, &v[1]);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, level, GL_TEXTURE_DEPTH, &v[2]);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, level, GL_TEXTURE_BORDER, &v[3]);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, level, GL_TEXTURE_INTERNAL_FORMAT, &v[4]);
    char name[48];
    snprintf(name, sizeof name, "level %d w h d border format", level);
    log_ints(name, 5, v);
  }
  GLfloat f;
  glGetTexLevelParameterfv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &f);
  log_float("level 0 width as float", f);
  glTexImage1D(GL_TEXTURE_1D, 0, GL_ALPHA, 8, 0, GL_ALPHA, GL_UNSIGNED_BYTE, img);
  GLint w1[2];
  glGetTexLevelParameteriv(GL_TEXTURE_1D, 0, GL_TEXTURE_WIDTH, &w1[0]);
  glGetTexLevelParameteriv(GL_TEXTURE_1D, 0, GL_TEXTURE_HEIGHT, &w1[1]);
  log_ints("1D width height", 2, w1);
  glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 4, 2, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
  GLint d3;
  glGetTexLevelParameteriv(GL_TEXTURE_3D, 0, GL_TEXTURE_DEPTH, &d3);
  log_int("3D depth", d3);
  glTexImage2D(GL_TEXTURE_CUBE_MAP_NEGATIVE_Y, 0, GL_RGB, 8, 8, 0, GL_RGB, GL_UNSIGNED_BYTE, img);
  GLint cw[2];
  glGetTexLevelParameteriv(GL_TEXTURE_CUBE_MAP_NEGATIVE_Y, 0, GL_TEXTURE_WIDTH, &cw[0]);
  glGetTexLevelParameteriv(GL_TEXTURE_CUBE_MAP_POSITIVE_Y, 0, GL_TEXTURE_WIDTH, &cw[1]);
  log_ints("cube -Y, +Y width", 2, cw);
  GLint x = 7;
  glGetTexLevelParameteriv(GL_TEXTURE_CUBE_MAP, 0, GL_TEXTURE_WIDTH, &x);
  log_error("GL_TEXTURE_CUBE_MAP target");
  glGetTexLevelParameteriv(GL_TEXTURE_2D, -1, GL_TEXTURE_WIDTH, &x);
  log_error("level -1");
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_MIN_FILTER, &x);
  log_error("GL_TEXTURE_MIN_FILTER pname");
  log_int("untouched", x);
  return case_finish();
}
