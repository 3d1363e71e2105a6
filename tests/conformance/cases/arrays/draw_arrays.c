/* glVertexPointer + glColorPointer with glDrawArrays, from a non-zero first vertex. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  static const GLfloat v[] = {0, 0, 2, 2, 60, 4, 30, 60, 34, 34, 62, 40, 40, 62};
  static const GLubyte c[] = {0,   0,   0,   255, 255, 0,   0,   255, 0,   255, 0,   255, 0,   0,
                              255, 255, 255, 255, 0,   255, 255, 0,   255, 255, 255, 0,   255, 255};
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glVertexPointer(2, GL_FLOAT, 0, v);
  glColorPointer(4, GL_UNSIGNED_BYTE, 0, c);
  glDrawArrays(GL_TRIANGLES, 1, 6);
  log_error("after glDrawArrays");
  GLint size;
  glGetIntegerv(GL_VERTEX_ARRAY_SIZE, &size);
  log_int("GL_VERTEX_ARRAY_SIZE", size);
  log_int("glIsEnabled(GL_COLOR_ARRAY)", glIsEnabled(GL_COLOR_ARRAY));
  return case_finish();
}
