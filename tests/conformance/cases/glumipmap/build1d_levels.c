/* gluBuild1DMipmaps (rescaled in the 16-bit form, uploaded as GL_UNSIGNED_SHORT), the *Levels
 * variants (GLU 1.3 3.2: level, base and max choose which levels are defined), and the
 * builders' return codes. */
#include <GL/glu.h>

#include "mip_util.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 8, 8);
  static GLubyte data[64 * 16];
  mip_pattern(data, (int)sizeof data, 77);
  GLuint tex[5];
  glGenTextures(5, tex);
  glBindTexture(GL_TEXTURE_1D, tex[0]);
  log_int("1D RGBA 16",
          gluBuild1DMipmaps(GL_TEXTURE_1D, GL_RGBA, 16, GL_RGBA, GL_UNSIGNED_BYTE, data));
  mip_log_levels(GL_TEXTURE_1D);
  glBindTexture(GL_TEXTURE_1D, tex[1]);
  log_int("1D RGB 11 SHORT", gluBuild1DMipmaps(GL_TEXTURE_1D, GL_RGB, 11, GL_RGB, GL_SHORT, data));
  mip_log_levels(GL_TEXTURE_1D);
  glBindTexture(GL_TEXTURE_1D, tex[2]);
  log_int("1D levels 2..3 of 8", gluBuild1DMipmapLevels(GL_TEXTURE_1D, GL_RGBA, 8, GL_RGBA,
                                                        GL_UNSIGNED_BYTE, 1, 2, 3, data));
  for (int level = 0; level < 5; ++level) {
    GLint w;
    glGetTexLevelParameteriv(GL_TEXTURE_1D, level, GL_TEXTURE_WIDTH, &w);
    log_int("level width", w);
  }
  glBindTexture(GL_TEXTURE_2D, tex[3]);
  log_int("2D levels 0..1 of 4x8", gluBuild2DMipmapLevels(GL_TEXTURE_2D, GL_RGBA, 4, 8, GL_RGBA,
                                                          GL_UNSIGNED_BYTE, 0, 0, 1, data));
  mip_log_levels(GL_TEXTURE_2D);
  glBindTexture(GL_TEXTURE_2D, tex[4]);
  log_int("2D levels 1..3 of 4x4 at 1",
          gluBuild2DMipmapLevels(GL_TEXTURE_2D, GL_RGBA, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, 1, 1, 3,
                                 data));
  for (int level = 0; level < 5; ++level) {
    GLint w;
    glGetTexLevelParameteriv(GL_TEXTURE_2D, level, GL_TEXTURE_WIDTH, &w);
    log_int("level width", w);
  }
  /* return codes */
  log_int("width 0",
          gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA, 0, 4, GL_RGBA, GL_UNSIGNED_BYTE, data));
  log_int("bad format",
          gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA, 4, 4, GL_TEXTURE_2D, GL_UNSIGNED_BYTE, data));
  log_int("bad type", gluBuild1DMipmaps(GL_TEXTURE_1D, GL_RGBA, 4, GL_RGBA, GL_DOUBLE, data));
  log_int("stencil", gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA, 4, 4, GL_STENCIL_INDEX,
                                       GL_UNSIGNED_BYTE, data));
  log_int("565 with RGBA",
          gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA, 4, 4, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, data));
  log_int("levels: base < level", gluBuild2DMipmapLevels(GL_TEXTURE_2D, GL_RGBA, 4, 4, GL_RGBA,
                                                         GL_UNSIGNED_BYTE, 2, 1, 2, data));
  log_int("levels: max > total", gluBuild2DMipmapLevels(GL_TEXTURE_2D, GL_RGBA, 4, 4, GL_RGBA,
                                                        GL_UNSIGNED_BYTE, 0, 0, 3, data));
  log_int("levels: non-power-of-two", gluBuild1DMipmapLevels(GL_TEXTURE_1D, GL_RGBA, 6, GL_RGBA,
                                                             GL_UNSIGNED_BYTE, 0, 0, 0, data));
  log_error("after the return codes");
  return case_finish();
}
