/* GL_PACK_ALIGNMENT 1, 2, 4, 8 with 3-pixel RGB rows: padding bytes are left untouched. */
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
  static const GLint align[4] = {1, 2, 4, 8};
  for (int i = 0; i < 4; ++i) {
    GLubyte buf[48];
    memset(buf, 0xCD, sizeof buf);
    glPixelStorei(GL_PACK_ALIGNMENT, align[i]);
    glReadPixels(6, 6, 3, 2, GL_RGB, GL_UNSIGNED_BYTE, buf);
    log_bytes(i == 0 ? "align 1" : i == 1 ? "align 2" : i == 2 ? "align 4" : "align 8", 36, buf);
  }
  glPixelStorei(GL_PACK_ALIGNMENT, 3);
  log_error("glPixelStorei(GL_PACK_ALIGNMENT, 3)");
  GLint a;
  glGetIntegerv(GL_PACK_ALIGNMENT, &a);
  log_int("GL_PACK_ALIGNMENT", a);
  return case_finish();
}
