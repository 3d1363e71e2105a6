/* The six base internal formats (and the legacy 1..4 component counts) drawn on screen: what the
 * store keeps of an 8-bit gradient with an alpha ramp (GL 1.5 3.8.1, table 3.16; Mesa's store is
 * the reference for the bits kept). */
#include "tex_util.h"

int main(int argc, char** argv) {
  static const GLenum kFormats[] = {
      GL_ALPHA, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_INTENSITY, GL_RGB, GL_RGBA, 1, 2, 3, 4};
  return tex_formats_case(argc, argv, kFormats, (int)(sizeof kFormats / sizeof kFormats[0]));
}
