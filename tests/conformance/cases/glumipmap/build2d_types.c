/* gluBuild2DMipmaps keeps the image in its own type while it halves and rescales (GLU 1.3 3.2);
 * each type averages with its own arithmetic. Every integer and packed type, a power-of-two
 * and a rescaled image each, levels read back in the type they were given in (so the log
 * shows what GLU computed, whatever rounding the texture store applies); 32-bit types are
 * read back as RGBA8. */
#include <GL/glu.h>

#include "mip_util.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 8, 8);
  static const struct {
    const char* name;
    GLenum format, type;
    int bytes; /* per pixel */
    int same;  /* read back in this type; 32-bit types as RGBA8 */
  } t[] = {
      {"BYTE", GL_RGBA, GL_BYTE, 4, 1},
      {"UNSIGNED_SHORT", GL_RGB, GL_UNSIGNED_SHORT, 6, 1},
      {"SHORT", GL_LUMINANCE_ALPHA, GL_SHORT, 4, 1},
      {"UNSIGNED_INT", GL_RGBA, GL_UNSIGNED_INT, 16, 0},
      {"INT", GL_RGB, GL_INT, 12, 0},
      {"3_3_2", GL_RGB, GL_UNSIGNED_BYTE_3_3_2, 1, 1},
      {"2_3_3_REV", GL_RGB, GL_UNSIGNED_BYTE_2_3_3_REV, 1, 1},
      {"5_6_5", GL_RGB, GL_UNSIGNED_SHORT_5_6_5, 2, 1},
      {"5_6_5_REV", GL_RGB, GL_UNSIGNED_SHORT_5_6_5_REV, 2, 1},
      {"4_4_4_4", GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4, 2, 1},
      {"4_4_4_4_REV", GL_BGRA, GL_UNSIGNED_SHORT_4_4_4_4_REV, 2, 1},
      {"5_5_5_1", GL_RGBA, GL_UNSIGNED_SHORT_5_5_5_1, 2, 1},
      {"1_5_5_5_REV", GL_RGBA, GL_UNSIGNED_SHORT_1_5_5_5_REV, 2, 1},
      {"8_8_8_8", GL_RGBA, GL_UNSIGNED_INT_8_8_8_8, 4, 1},
      {"8_8_8_8_REV", GL_BGRA, GL_UNSIGNED_INT_8_8_8_8_REV, 4, 1},
      {"10_10_10_2", GL_RGBA, GL_UNSIGNED_INT_10_10_10_2, 4, 0},
      {"2_10_10_10_REV", GL_RGBA, GL_UNSIGNED_INT_2_10_10_10_REV, 4, 0},
  };
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  for (unsigned i = 0; i < sizeof t / sizeof t[0]; ++i) {
    mip_build_2d_as(t[i].name, GL_RGBA, 4, 4, t[i].format, t[i].type, 16 * t[i].bytes, 20 + i,
                    t[i].same, t[i].bytes);
    mip_build_2d_as(t[i].name, GL_RGBA, 5, 3, t[i].format, t[i].type, 15 * t[i].bytes, 40 + i,
                    t[i].same, t[i].bytes);
  }
  return case_finish();
}
