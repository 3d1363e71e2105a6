/* gluScaleImage's return codes: empty sizes succeed doing nothing, negative sizes, unknown
 * formats and types, and packed types with a format of another component count. */
#include <GL/glu.h>
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 8, 8);
  GLubyte in[64] = {1, 2, 3, 4};
  GLubyte out[64] = {0};
  log_int("zero width", gluScaleImage(GL_RGBA, 0, 2, GL_UNSIGNED_BYTE, in, 2, 2, GL_UNSIGNED_BYTE, out));
  log_int("zero out height", gluScaleImage(GL_RGBA, 2, 2, GL_UNSIGNED_BYTE, in, 2, 0, GL_UNSIGNED_BYTE, out));
  log_int("zero beats negative", gluScaleImage(GL_RGBA, 0, -1, GL_UNSIGNED_BYTE, in, 2, 2, GL_UNSIGNED_BYTE, out));
  log_int("negative", gluScaleImage(GL_RGBA, -2, 2, GL_UNSIGNED_BYTE, in, 2, 2, GL_UNSIGNED_BYTE, out));
  log_int("negative beats enum", gluScaleImage(GL_TEXTURE_2D, 2, 2, GL_UNSIGNED_BYTE, in, -2, 2, GL_UNSIGNED_BYTE, out));
  log_int("bad format", gluScaleImage(GL_TEXTURE_2D, 2, 2, GL_UNSIGNED_BYTE, in, 2, 2, GL_UNSIGNED_BYTE, out));
  log_int("bad type in", gluScaleImage(GL_RGBA, 2, 2, GL_DOUBLE, in, 2, 2, GL_UNSIGNED_BYTE, out));
  log_int("bad type out", gluScaleImage(GL_RGBA, 2, 2, GL_UNSIGNED_BYTE, in, 2, 2, GL_RGBA, out));
  log_int("565 with rgba", gluScaleImage(GL_RGBA, 2, 2, GL_UNSIGNED_SHORT_5_6_5, in, 2, 2, GL_UNSIGNED_BYTE, out));
  log_int("4444 out with rgb", gluScaleImage(GL_RGB, 2, 2, GL_UNSIGNED_BYTE, in, 2, 2, GL_UNSIGNED_SHORT_4_4_4_4, out));
  log_int("enum beats operation", gluScaleImage(GL_RGB, 2, 2, GL_UNSIGNED_SHORT_4_4_4_4, in, 2, 2, GL_DOUBLE, out));
  log_str("string", (const char*)gluErrorString(GLU_INVALID_OPERATION));
  log_bytes("untouched", 4, out);
  log_error("after the calls");
  glClear(GL_COLOR_BUFFER_BIT);
  return case_finish();
}
