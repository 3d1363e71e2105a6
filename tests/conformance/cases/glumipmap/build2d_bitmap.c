/* gluBuild2DMipmaps with GL_BITMAP (GLU 1.3 3.2): libGLU unpacks the bits to its 16-bit form
 * and uploads GL_COLOR_INDEX GL_UNSIGNED_SHORT levels, which GL turns into RGBA through the
 * index maps (GL 1.5 3.6.4, 3.8.1). */
#include <GL/glu.h>

#include "mip_util.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 8, 8);
  static GLubyte data[64];
  mip_pattern(data, (int)sizeof data, 78);
  GLuint tex;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  log_int("2D GL_BITMAP 8x8",
          gluBuild2DMipmaps(GL_TEXTURE_2D, GL_LUMINANCE, 8, 8, GL_COLOR_INDEX, GL_BITMAP, data));
  log_error("after the bitmap");
  mip_log_levels(GL_TEXTURE_2D);
  return case_finish();
}
