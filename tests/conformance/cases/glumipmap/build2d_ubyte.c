/* gluBuild2DMipmaps with GL_UNSIGNED_BYTE (GLU 1.3 3.2): power-of-two images are halved as they
 * are, others first rescaled to the nearest power of two (6x5 -> 8x4, 3x3 -> 4x4, 12x7 ->
 * 16x8); every format's levels read back with glGetTexImage. The last texture is drawn. */
#include <GL/glu.h>

#include "mip_util.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  mip_build_2d("RGBA 8x8", GL_RGBA, 8, 8, GL_RGBA, GL_UNSIGNED_BYTE, 8 * 8 * 4, 1);
  mip_build_2d("RGBA 8x2", GL_RGBA, 8, 2, GL_RGBA, GL_UNSIGNED_BYTE, 8 * 2 * 4, 2);
  mip_build_2d("RGBA 1x4", GL_RGBA, 1, 4, GL_RGBA, GL_UNSIGNED_BYTE, 4 * 4, 3);
  mip_build_2d("RGB 6x5", GL_RGB, 6, 5, GL_RGB, GL_UNSIGNED_BYTE, 8 * 5 * 3, 4);
  mip_build_2d("RGB 3x3 into RGBA", GL_RGBA, 3, 3, GL_RGB, GL_UNSIGNED_BYTE, 4 * 3 * 3, 5);
  mip_build_2d("LUMINANCE_ALPHA 12x7", GL_LUMINANCE_ALPHA, 12, 7, GL_LUMINANCE_ALPHA,
               GL_UNSIGNED_BYTE, 12 * 8 * 2, 6);
  mip_build_2d("LUMINANCE 5x9", GL_LUMINANCE, 5, 9, GL_LUMINANCE, GL_UNSIGNED_BYTE, 8 * 9, 7);
  mip_build_2d("BGRA 16x3 as 3", 3, 16, 3, GL_BGRA, GL_UNSIGNED_BYTE, 16 * 3 * 4, 8);
  mip_build_2d("ALPHA 2x2", GL_ALPHA, 2, 2, GL_ALPHA, GL_UNSIGNED_BYTE, 4 * 2, 9);
  GLuint tex;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  static GLubyte data[20 * 13 * 4];
  mip_pattern(data, (int)sizeof data, 10);
  log_int("20x13",
          gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA, 20, 13, GL_RGBA, GL_UNSIGNED_BYTE, data));
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glEnable(GL_TEXTURE_2D);
  case_pixel_projection();
  static const float size[5] = {32, 16, 8, 4, 2};
  float x = 0;
  for (int i = 0; i < 5; ++i) { /* each quad minifies to one level */
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0);
    glVertex2f(x, 0);
    glTexCoord2f(1, 0);
    glVertex2f(x + size[i] / 2, 0);
    glTexCoord2f(1, 1);
    glVertex2f(x + size[i] / 2, size[i] / 2);
    glTexCoord2f(0, 1);
    glVertex2f(x, size[i] / 2);
    glEnd();
    x += size[i] / 2 + 2;
  }
  return case_finish();
}
