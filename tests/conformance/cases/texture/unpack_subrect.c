/* GL_UNPACK_ROW_LENGTH, GL_UNPACK_SKIP_PIXELS and GL_UNPACK_SKIP_ROWS select a 4x4 window of a
 * 9-texel-wide RGBA source for glTexImage2D and a 2x2 one for glTexSubImage2D (GL 1.5 3.6.4). */
#include "tex_util.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 32);
  tex_stage();
  GLubyte src[9 * 8 * 4];
  for (int k = 0; k < (int)sizeof src; ++k) src[k] = (GLubyte)(k * 29 + 3);
  for (int k = 3; k < (int)sizeof src; k += 4) src[k] = 255;
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 9);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 3);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 2);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, src);
  glEnable(GL_TEXTURE_2D);
  tex_params(GL_NEAREST, GL_NEAREST, GL_REPEAT);
  tex_quad(0, 0, 32, 32, 0, 0, 1, 1);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 5);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 1, 1, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, src);
  tex_quad(32, 0, 64, 32, 0, 0, 1, 1);
  GLubyte back[64];
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, back);
  log_bytes("texels", 64, back);
  GLint v[3];
  glGetIntegerv(GL_UNPACK_ROW_LENGTH, &v[0]);
  glGetIntegerv(GL_UNPACK_SKIP_PIXELS, &v[1]);
  glGetIntegerv(GL_UNPACK_SKIP_ROWS, &v[2]);
  log_ints("ROW_LENGTH SKIP_PIXELS SKIP_ROWS", 3, v);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, -1);
  log_error("row length -1");
  return case_finish();
}
