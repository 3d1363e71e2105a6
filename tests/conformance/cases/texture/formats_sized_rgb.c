/* Sized RGB(A) formats: RGB5_A1, RGBA4, R3_G3_B2, RGBA2, RGB4, RGB5, RGB8, RGBA8 drawn on screen:
 * what the store keeps of an 8-bit gradient with an alpha ramp (GL 1.5 3.8.1, table 3.16; Mesa's
 * store is the reference for the bits kept). */
#include "tex_util.h"

int main(int argc, char** argv) {
  static const GLenum kFormats[] = {GL_RGB5_A1, GL_RGBA4, GL_R3_G3_B2, GL_RGBA2,
                                    GL_RGB4,    GL_RGB5,  GL_RGB8,     GL_RGBA8};
  return tex_formats_case(argc, argv, kFormats, (int)(sizeof kFormats / sizeof kFormats[0]));
}
