/* GL_UNPACK_IMAGE_HEIGHT and GL_UNPACK_SKIP_IMAGES (GL 1.5 3.8.1) select a 4x4x4 block of a
 * source of 6 images of 5 rows; the four slices are drawn with r at their centres. */
#include "tex_util.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 128, 32);
  tex_stage();
  static GLubyte src[6 * 5 * 4 * 4];
  for (int k = 0; k < (int)sizeof src; ++k) src[k] = (GLubyte)(k * 41 + 5);
  for (int k = 3; k < (int)sizeof src; k += 4) src[k] = 255;
  glPixelStorei(GL_UNPACK_IMAGE_HEIGHT, 5);
  glPixelStorei(GL_UNPACK_SKIP_IMAGES, 1);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 1);
  glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 4, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, src);
  log_error("glTexImage3D");
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glEnable(GL_TEXTURE_3D);
  for (int k = 0; k < 4; ++k) {
    const float r = ((float)k + 0.5f) / 4.0f, x = 32.0f * (float)k;
    tex_quad_r(x, 0, x + 32, 32, r, r);
  }
  static GLubyte back[256];
  glGetTexImage(GL_TEXTURE_3D, 0, GL_RGBA, GL_UNSIGNED_BYTE, back);
  log_bytes("texels", 256, back);
  GLint v[2];
  glGetIntegerv(GL_UNPACK_IMAGE_HEIGHT, &v[0]);
  glGetIntegerv(GL_UNPACK_SKIP_IMAGES, &v[1]);
  log_ints("IMAGE_HEIGHT SKIP_IMAGES", 2, v);
  return case_finish();
}
