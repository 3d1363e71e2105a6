/* The component sizes of the formats whose precision is at most 8 bits per component, as
 * glGetTexLevelParameter reports them (what the store keeps; GL 1.5 3.8.1, table 6.20). */
#include <stdio.h>

#include "tex_util.h"

static const GLenum kFormats[] = {GL_ALPHA8,
                                  GL_LUMINANCE8,
                                  GL_LUMINANCE8_ALPHA8,
                                  GL_INTENSITY8,
                                  GL_RGB8,
                                  GL_RGBA8,
                                  GL_RGBA4,
                                  GL_RGB5_A1,
                                  GL_RGB4,
                                  GL_RGB5,
                                  GL_R3_G3_B2,
                                  GL_RGBA2,
                                  GL_ALPHA4,
                                  GL_LUMINANCE4,
                                  GL_INTENSITY4,
                                  GL_LUMINANCE4_ALPHA4,
                                  GL_LUMINANCE6_ALPHA2};

int main(int argc, char** argv) {
  case_init(argc, argv, 16, 16);
  GLubyte img[4 * 4 * 4] = {0};
  const GLenum pn[6] = {GL_TEXTURE_RED_SIZE,       GL_TEXTURE_GREEN_SIZE,
                        GL_TEXTURE_BLUE_SIZE,      GL_TEXTURE_ALPHA_SIZE,
                        GL_TEXTURE_LUMINANCE_SIZE, GL_TEXTURE_INTENSITY_SIZE};
  for (size_t k = 0; k < sizeof kFormats / sizeof kFormats[0]; ++k) {
    glTexImage2D(GL_TEXTURE_2D, 0, (GLint)kFormats[k], 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    GLint v[6];
    for (int i = 0; i < 6; ++i) glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, pn[i], &v[i]);
    char name[64];
    snprintf(name, sizeof name, "format 0x%04x R G B A L I sizes", (unsigned)kFormats[k]);
    log_ints(name, 6, v);
  }
  log_error("after the queries");
  return case_finish();
}
