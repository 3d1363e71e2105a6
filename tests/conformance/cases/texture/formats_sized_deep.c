/* Formats deeper than 8 bits a component (held in 8 bits) drawn on screen: what the store keeps of
 * an 8-bit gradient with an alpha ramp (GL 1.5 3.8.1, table 3.16; Mesa's store is the reference for
 * the bits kept). */
#include "tex_util.h"

int main(int argc, char** argv) {
  static const GLenum kFormats[] = {GL_RGB10,
                                    GL_RGB10_A2,
                                    GL_RGB12,
                                    GL_RGBA12,
                                    GL_RGB16,
                                    GL_RGBA16,
                                    GL_ALPHA12,
                                    GL_ALPHA16,
                                    GL_LUMINANCE12,
                                    GL_LUMINANCE16,
                                    GL_LUMINANCE12_ALPHA12,
                                    GL_INTENSITY16};
  return tex_formats_case(argc, argv, kFormats, (int)(sizeof kFormats / sizeof kFormats[0]));
}
