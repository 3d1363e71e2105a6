/* GL_COLOR_INDEX texture images through the pixel transfer of indices (GL 1.5 §3.6.5): maps of
 * 1, 4, 64 and 256 entries (the index masked by size - 1 per component), GL_INDEX_SHIFT left and
 * right (arithmetic, signed indices) and GL_INDEX_OFFSET, and GL_MAP_COLOR, which does not matter:
 * in an RGBA context colour indices always go through the I_TO_* maps. */
#include "color_index_util.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 32);
  tex_stage();
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  GLubyte ub[16];
  GLshort ss[16];
  for (int i = 0; i < 16; ++i) {
    ub[i] = (GLubyte)(i * 37 + 11);
    ss[i] = (GLshort)(i * 45 - 300);
  }
  ci_maps(256, 64, 4, 1);
  ci_image_2d(0, "maps 256/64/4/1", GL_RGBA, 4, 4, GL_UNSIGNED_BYTE, ub);
  ci_maps(1, 4, 256, 64);
  ci_image_2d(1, "maps 1/4/256/64", GL_RGBA, 4, 4, GL_UNSIGNED_BYTE, ub);
  ci_maps(64, 256, 16, 8);
  glPixelTransferi(GL_INDEX_SHIFT, 2);
  ci_image_2d(2, "shift 2", GL_RGBA, 4, 4, GL_UNSIGNED_BYTE, ub);
  glPixelTransferi(GL_INDEX_SHIFT, -3);
  ci_image_2d(3, "shift -3", GL_RGBA, 4, 4, GL_SHORT, ss);
  glPixelTransferi(GL_INDEX_OFFSET, 29);
  ci_image_2d(4, "shift -3 offset 29", GL_RGBA, 4, 4, GL_SHORT, ss);
  glPixelTransferi(GL_INDEX_SHIFT, 0);
  glPixelTransferi(GL_INDEX_OFFSET, -7);
  ci_image_2d(5, "offset -7", GL_RGBA, 4, 4, GL_UNSIGNED_BYTE, ub);
  glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
  ci_image_2d(6, "offset -7 MAP_COLOR", GL_RGBA, 4, 4, GL_UNSIGNED_BYTE, ub);
  glPixelTransferi(GL_MAP_COLOR, GL_FALSE);
  glPixelTransferi(GL_INDEX_OFFSET, 0);
  /* Colour scale and bias apply to RGBA groups, not to the colours indices are mapped to. */
  glPixelTransferf(GL_RED_SCALE, 0.5f);
  glPixelTransferf(GL_GREEN_BIAS, 0.25f);
  ci_image_2d(7, "RED_SCALE GREEN_BIAS", GL_RGBA, 4, 4, GL_UNSIGNED_BYTE, ub);
  glPixelTransferf(GL_RED_SCALE, 1.0f);
  glPixelTransferf(GL_GREEN_BIAS, 0.0f);
  return case_finish();
}
