/* glCopyTexSubImage1D and glCopyTexSubImage3D (GL 1.5 3.8.2): a framebuffer row replaces part
 * of a 1D texture; a framebuffer rectangle replaces part of slice 2 of a 3D texture. */
#include "tex_util.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 96, 32);
  tex_stage();
  glBegin(GL_QUADS);
  glColor3f(1, 0, 0);
  glVertex2f(0, 0);
  glColor3f(0, 1, 0);
  glVertex2f(16, 0);
  glColor3f(0, 0, 1);
  glVertex2f(16, 16);
  glColor3f(1, 1, 0);
  glVertex2f(0, 16);
  glEnd();
  GLubyte line[16 * 16 * 4]; /* tex_gradient fills n x n; the 1D image is row 0 */
  tex_gradient(line, 16);
  glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, line);
  glCopyTexSubImage1D(GL_TEXTURE_1D, 0, 4, 0, 8, 8);
  log_error("glCopyTexSubImage1D");
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glEnable(GL_TEXTURE_1D);
  tex_quad(16, 0, 48, 32, 0, 0, 1, 1);
  glDisable(GL_TEXTURE_1D);
  static GLubyte vol[8 * 8 * 4 * 4];
  for (int k = 0; k < (int)sizeof vol; ++k) vol[k] = (k & 3) == 3 ? 255 : (GLubyte)(k * 13);
  glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 8, 8, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, vol);
  glCopyTexSubImage3D(GL_TEXTURE_3D, 0, 2, 2, 2, 4, 4, 6, 6);
  log_error("glCopyTexSubImage3D");
  glCopyTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 4, 0, 0, 1, 1);
  log_error("zoffset 4 of depth 4");
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glEnable(GL_TEXTURE_3D);
  tex_quad_r(56, 0, 88, 32, 0.625f, 0.625f);
  return case_finish();
}
