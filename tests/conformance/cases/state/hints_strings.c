/* glHint targets and modes read back; glGetString returns non-empty strings. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 8, 8);
  static const GLenum targets[4] = {GL_PERSPECTIVE_CORRECTION_HINT, GL_POINT_SMOOTH_HINT,
                                    GL_LINE_SMOOTH_HINT, GL_POLYGON_SMOOTH_HINT};
  static const GLenum modes[3] = {GL_FASTEST, GL_NICEST, GL_DONT_CARE};
  for (int t = 0; t < 4; ++t) {
    glHint(targets[t], modes[t % 3]);
    GLint v;
    glGetIntegerv(targets[t], &v);
    log_int("hint", v);
  }
  static const GLenum names[4] = {GL_VENDOR, GL_RENDERER, GL_VERSION, GL_EXTENSIONS};
  for (int i = 0; i < 4; ++i) {
    const GLubyte* s = glGetString(names[i]);
    log_int("glGetString non-NULL", s != NULL);
  }
  const char* v = (const char*)glGetString(GL_VERSION);
  log_int("GL_VERSION starts with 1.x or later", v && v[0] >= '1' && v[0] <= '9' && v[1] == '.');
  return case_finish();
}
