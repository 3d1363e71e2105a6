/* Magnification with GL_NEAREST: an 8x8 gradient stretched over a rotated quad, so texel
 * edges cross pixels at every angle (GL 1.5 3.8.9). */
#include "tex_util.h"

int main(int argc, char** argv) {
  return tex_mag_case(argc, argv, GL_NEAREST);
}
