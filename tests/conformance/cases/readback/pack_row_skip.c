/* GL_PACK_ROW_LENGTH, GL_PACK_SKIP_PIXELS and GL_PACK_SKIP_ROWS place the pixels in a larger image.
 */
#include <string.h>
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 16, 16);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  glColor4f(1, 0.5f, 0.25f, 0.75f);
  glRectf(0, 0, 8, 8);
  glColor4f(0, 0.25f, 1, 0.5f);
  glRectf(8, 0, 16, 8);
  glColor4f(1, 1, 1, 1);
  glRectf(0, 8, 16, 16);
  GLubyte buf[6 * 5 * 4];
  memset(buf, 0, sizeof buf);
  glPixelStorei(GL_PACK_ROW_LENGTH, 6);
  glPixelStorei(GL_PACK_SKIP_PIXELS, 2);
  glPixelStorei(GL_PACK_SKIP_ROWS, 1);
  glReadPixels(6, 6, 3, 3, GL_RGBA, GL_UNSIGNED_BYTE, buf);
  for (int r = 0; r < 5; ++r) log_bytes("row", 24, buf + r * 24);
  GLint v[3];
  glGetIntegerv(GL_PACK_ROW_LENGTH, &v[0]);
  glGetIntegerv(GL_PACK_SKIP_PIXELS, &v[1]);
  glGetIntegerv(GL_PACK_SKIP_ROWS, &v[2]);
  log_ints("row length, skip pixels, skip rows", 3, v);
  glPixelStorei(GL_PACK_ROW_LENGTH, -1);
  log_error("glPixelStorei(GL_PACK_ROW_LENGTH, -1)");
  return case_finish();
}
