/* gluBuild3DMipmaps and gluBuild3DMipmapLevels (GLU 1.3 3.2): cubes and boxes are halved in
 * their own type down to 1x1x1 (8x4x2 -> 4x2x1 -> 2x1x1 -> 1x1x1), other sizes first rescaled to
 * the nearest power of two through GLU's 16-bit form (5x3x6 -> 4x4x8), the unpack modes honoured
 * (alignment, skips, image height) and restored; every level read back with glGetTexImage. The
 * errors GLU returns, then one mipmapped 3D texture drawn as slices at three depths. */
#include <GL/glu.h>

#include "mip_util.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  mip_build_3d_as("RGBA 8x8x8", GL_RGBA, 8, 8, 8, GL_RGBA, GL_UNSIGNED_BYTE, 8 * 8 * 8 * 4, 1, 0, 4);
  mip_build_3d_as("RGBA 8x4x2", GL_RGBA, 8, 4, 2, GL_RGBA, GL_UNSIGNED_BYTE, 8 * 4 * 2 * 4, 2, 0, 4);
  mip_build_3d_as("RGBA 2x8x4", GL_RGBA, 2, 8, 4, GL_RGBA, GL_UNSIGNED_BYTE, 2 * 8 * 4 * 4, 3, 0, 4);
  mip_build_3d_as("RGBA 1x1x8", GL_RGBA, 1, 1, 8, GL_RGBA, GL_UNSIGNED_BYTE, 8 * 4, 4, 0, 4);
  mip_build_3d_as("RGB 5x3x6", GL_RGB, 5, 3, 6, GL_RGB, GL_UNSIGNED_BYTE, 5 * 3 * 6 * 3, 5, 0, 4);
  mip_build_3d_as("LUMINANCE 4x4x4", GL_LUMINANCE, 4, 4, 4, GL_LUMINANCE, GL_UNSIGNED_BYTE, 64, 6,
                  0, 4);
  mip_build_3d_as("LUMINANCE_ALPHA UNSIGNED_SHORT 4x4x4", GL_LUMINANCE_ALPHA, 4, 4, 4,
                  GL_LUMINANCE_ALPHA, GL_UNSIGNED_SHORT, 64 * 4, 7, 0, 4);
  mip_build_3d_as("RGB 5_6_5 4x4x4", GL_RGB, 4, 4, 4, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, 64 * 2, 8, 1,
                  2);
  mip_build_3d_as("RGBA 4_4_4_4 3x3x3", GL_RGBA, 3, 3, 3, GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4,
                  27 * 2, 9, 1, 2);
  mip_build_3d_as("BGRA 8_8_8_8_REV 2x2x2", GL_RGBA, 2, 2, 2, GL_BGRA,
                  GL_UNSIGNED_INT_8_8_8_8_REV, 8 * 4, 10, 1, 4);

  /* Unpack modes: 4x4x4 inside a client image of 5-row images (image height, skips). A row
   * length above the width is left out: libGLU's 3D halving then reads past the image GL
   * defines (it adds each image's padding as if its rows had none), where softgl reads 0. */
  static GLubyte box[6 * 5 * 7 * 4];
  mip_pattern(box, (int)sizeof box, 11);
  glPixelStorei(GL_UNPACK_IMAGE_HEIGHT, 5);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 1);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 1);
  glPixelStorei(GL_UNPACK_SKIP_IMAGES, 2);
  GLuint tex;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_3D, tex);
  log_int("boxed 4x4x4",
          gluBuild3DMipmaps(GL_TEXTURE_3D, GL_RGBA, 4, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, box));
  static const GLenum modes[] = {GL_UNPACK_ROW_LENGTH, GL_UNPACK_IMAGE_HEIGHT,
                                 GL_UNPACK_SKIP_PIXELS, GL_UNPACK_SKIP_ROWS,
                                 GL_UNPACK_SKIP_IMAGES, GL_UNPACK_ALIGNMENT};
  for (int i = 0; i < 6; ++i) {
    GLint v = -1;
    glGetIntegerv(modes[i], &v);
    log_int("unpack mode after the build", v);
  }
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glPixelStorei(GL_UNPACK_IMAGE_HEIGHT, 0);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
  glPixelStorei(GL_UNPACK_SKIP_IMAGES, 0);
  mip_log_levels_3d_as(GL_RGBA, GL_UNSIGNED_BYTE, 4);

  /* The Levels form: an 8x8x4 image as levels 1..4 of which 2..3 are kept. */
  static GLubyte lv[8 * 8 * 4 * 4];
  mip_pattern(lv, (int)sizeof lv, 12);
  glBindTexture(GL_TEXTURE_3D, tex);
  log_int("levels 1, base 2, max 3",
          gluBuild3DMipmapLevels(GL_TEXTURE_3D, GL_RGBA, 8, 8, 4, GL_RGBA, GL_UNSIGNED_BYTE, 1, 2,
                                 3, lv));
  mip_log_levels_3d_as(GL_RGBA, GL_UNSIGNED_BYTE, 4);
  log_int("levels: base below user level",
          gluBuild3DMipmapLevels(GL_TEXTURE_3D, GL_RGBA, 8, 8, 4, GL_RGBA, GL_UNSIGNED_BYTE, 2, 1,
                                 3, lv));
  log_int("levels: max past the last level",
          gluBuild3DMipmapLevels(GL_TEXTURE_3D, GL_RGBA, 8, 8, 4, GL_RGBA, GL_UNSIGNED_BYTE, 0, 0,
                                 4, lv));
  log_int("GL_BITMAP", gluBuild3DMipmaps(GL_TEXTURE_3D, GL_RGBA, 4, 4, 4, GL_COLOR_INDEX,
                                         GL_BITMAP, lv));
  log_int("depth 0",
          gluBuild3DMipmaps(GL_TEXTURE_3D, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, lv));
  log_int("packed type with the wrong format",
          gluBuild3DMipmaps(GL_TEXTURE_3D, GL_RGBA, 4, 4, 4, GL_RGB, GL_UNSIGNED_SHORT_4_4_4_4, lv));
  log_int("bad format", gluBuild3DMipmaps(GL_TEXTURE_3D, GL_RGBA, 4, 4, 4, GL_INTENSITY,
                                          GL_UNSIGNED_BYTE, lv));
  log_error("after the builds");

  /* Drawn: a 16x16x16 mipmapped texture, three slices minified to different levels. */
  static GLubyte vol[16 * 16 * 16 * 4];
  mip_pattern(vol, (int)sizeof vol, 13);
  glBindTexture(GL_TEXTURE_3D, tex);
  log_int("16x16x16", gluBuild3DMipmaps(GL_TEXTURE_3D, GL_RGBA, 16, 16, 16, GL_RGBA,
                                        GL_UNSIGNED_BYTE, vol));
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glEnable(GL_TEXTURE_3D);
  case_pixel_projection();
  static const float size[3] = {32, 16, 8}, r[3] = {0.25f, 0.5f, 0.75f};
  float x = 0;
  for (int i = 0; i < 3; ++i) { /* each quad is 1/2, 1/4, 1/8 of the texture's size */
    const float s = size[i] / 2;
    glBegin(GL_QUADS);
    glTexCoord3f(0, 0, r[i]);
    glVertex2f(x, 0);
    glTexCoord3f(1, 0, r[i]);
    glVertex2f(x + s, 0);
    glTexCoord3f(1, 1, r[i]);
    glVertex2f(x + s, s);
    glTexCoord3f(0, 1, r[i]);
    glVertex2f(x, s);
    glEnd();
    x += s + 2;
  }
  glDeleteTextures(1, &tex);
  return case_finish();
}
