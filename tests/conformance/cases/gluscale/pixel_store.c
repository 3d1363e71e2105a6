/* gluScaleImage honours the unpack modes for its input (alignment, row length, skip rows and
 * pixels, swap bytes) and the pack modes for its output; bytes outside the output stay. */
#include <GL/glu.h>
#include <string.h>
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 16, 16);
  GLubyte in[256];
  GLubyte out[256];
  for (int i = 0; i < 256; ++i) in[i] = (GLubyte)((i * 29 + 3) % 256);

  glPixelStorei(GL_UNPACK_ALIGNMENT, 8);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 7);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 2);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 1);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  memset(out, 0xEE, sizeof out);
  log_int("rgb unpack modes", gluScaleImage(GL_RGB, 3, 3, GL_UNSIGNED_BYTE, in, 5, 2,
                                            GL_UNSIGNED_BYTE, out));
  log_bytes("rgb unpack modes", 48, out);

  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
  glPixelStorei(GL_PACK_ROW_LENGTH, 6);
  glPixelStorei(GL_PACK_SKIP_ROWS, 1);
  glPixelStorei(GL_PACK_SKIP_PIXELS, 2);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  memset(out, 0xEE, sizeof out);
  log_int("luminance pack modes", gluScaleImage(GL_LUMINANCE, 4, 4, GL_UNSIGNED_BYTE, in, 3, 3,
                                                GL_UNSIGNED_BYTE, out));
  log_bytes("luminance pack modes", 30, out);

  glPixelStorei(GL_PACK_ROW_LENGTH, 0);
  glPixelStorei(GL_PACK_SKIP_ROWS, 0);
  glPixelStorei(GL_PACK_SKIP_PIXELS, 0);
  glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_TRUE);
  memset(out, 0xEE, sizeof out);
  log_int("ushort swapped in", gluScaleImage(GL_LUMINANCE_ALPHA, 2, 2, GL_UNSIGNED_SHORT, in, 3, 1,
                                             GL_UNSIGNED_SHORT, out));
  log_bytes("ushort swapped in", 12, out);
  glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_FALSE);
  glPixelStorei(GL_PACK_SWAP_BYTES, GL_TRUE);
  memset(out, 0xEE, sizeof out);
  log_int("int swapped out", gluScaleImage(GL_RGBA, 2, 1, GL_UNSIGNED_BYTE, in, 1, 1, GL_INT, out));
  log_bytes("int swapped out", 16, out);
  glClear(GL_COLOR_BUFFER_BIT);
  return case_finish();
}
