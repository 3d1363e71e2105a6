/* Sized alpha, luminance and intensity formats drawn on screen: what the store keeps of an 8-bit
 * gradient with an alpha ramp (GL 1.5 3.8.1, table 3.16; Mesa's store is the reference for the bits
 * kept). */
#include "tex_util.h"

int main(int argc, char** argv) {
  static const GLenum kFormats[] = {GL_ALPHA4,
                                    GL_ALPHA8,
                                    GL_LUMINANCE4,
                                    GL_LUMINANCE8,
                                    GL_LUMINANCE4_ALPHA4,
                                    GL_LUMINANCE6_ALPHA2,
                                    GL_LUMINANCE8_ALPHA8,
                                    GL_INTENSITY4,
                                    GL_INTENSITY8};
  return tex_formats_case(argc, argv, kFormats, (int)(sizeof kFormats / sizeof kFormats[0]));
}
