/* glCopyTexImage2D and glCopyTexImage1D from the colour buffer (GL 1.5 3.8.2): a smooth
 * triangle is drawn, copied from (4, 6) into a 16x16 texture and into a 16-wide 1D texture
 * with internal formats RGB and LUMINANCE, then drawn beside the source. */
#include "tex_util.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 96, 48);
  tex_stage();
  glBegin(GL_TRIANGLES);
  glColor3f(1, 0, 0);
  glVertex2f(2, 2);
  glColor3f(0, 1, 0);
  glVertex2f(30, 4);
  glColor3f(0, 0, 1);
  glVertex2f(10, 26);
  glEnd();
  glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 4, 6, 16, 16, 0);
  log_error("glCopyTexImage2D");
  tex_params(GL_NEAREST, GL_NEAREST, GL_REPEAT);
  glEnable(GL_TEXTURE_2D);
  tex_quad(32, 0, 64, 32, 0, 0, 1, 1);
  glDisable(GL_TEXTURE_2D);
  glCopyTexImage1D(GL_TEXTURE_1D, 0, GL_LUMINANCE, 4, 10, 16, 0);
  log_error("glCopyTexImage1D");
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glEnable(GL_TEXTURE_1D);
  tex_quad(64, 0, 96, 32, 0, 0, 1, 1);
  GLint v[2];
  glGetTexLevelParameteriv(GL_TEXTURE_1D, 0, GL_TEXTURE_WIDTH, &v[0]);
  glGetTexLevelParameteriv(GL_TEXTURE_1D, 0, GL_TEXTURE_INTERNAL_FORMAT, &v[1]);
  log_ints("1D width internal format", 2, v);
  glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 0, 0, 16, 16, 2);
  log_error("border 2");
  return case_finish();
}
