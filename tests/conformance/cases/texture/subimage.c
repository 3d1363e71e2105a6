/* glTexSubImage2D and glTexSubImage1D replace rectangles of defined images, including
 * one at the far corner; offsets outside the image are GL_INVALID_VALUE (GL 1.5 3.8.2). */
#include "tex_util.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 96, 48);
  tex_stage();
  GLubyte img[8 * 8 * 4], sub[3 * 2 * 4];
  tex_gradient(img, 8);
  for (int i = 0; i < 6; ++i) {
    sub[4 * i] = 255;
    sub[4 * i + 1] = (GLubyte)(i * 40);
    sub[4 * i + 2] = 0;
    sub[4 * i + 3] = 255;
  }
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 2, 1, 3, 2, GL_RGBA, GL_UNSIGNED_BYTE, sub);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 5, 6, 3, 2, GL_RGBA, GL_UNSIGNED_BYTE, sub);
  log_error("inside");
  glTexSubImage2D(GL_TEXTURE_2D, 0, 6, 6, 3, 2, GL_RGBA, GL_UNSIGNED_BYTE, sub);
  log_error("past the right edge");
  glTexSubImage2D(GL_TEXTURE_2D, 0, -1, 0, 3, 2, GL_RGBA, GL_UNSIGNED_BYTE, sub);
  log_error("negative offset");
  glTexSubImage2D(GL_TEXTURE_2D, 1, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, sub);
  log_error("undefined level");
  tex_params(GL_NEAREST, GL_NEAREST, GL_REPEAT);
  glEnable(GL_TEXTURE_2D);
  tex_quad(0, 0, 48, 48, 0, 0, 1, 1);
  glDisable(GL_TEXTURE_2D);
  GLubyte line[8 * 8 * 4]; /* tex_gradient fills n x n; the 1D image is row 0 */
  tex_gradient(line, 8);
  glTexImage1D(GL_TEXTURE_1D, 0, GL_RGB, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, line);
  glTexSubImage1D(GL_TEXTURE_1D, 0, 3, 3, GL_RGBA, GL_UNSIGNED_BYTE, sub);
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glEnable(GL_TEXTURE_1D);
  tex_quad(48, 0, 96, 48, 0, 0, 1, 1);
  GLubyte back[8 * 4];
  glGetTexImage(GL_TEXTURE_1D, 0, GL_RGBA, GL_UNSIGNED_BYTE, back);
  log_bytes("1D texels", 32, back);
  return case_finish();
}
