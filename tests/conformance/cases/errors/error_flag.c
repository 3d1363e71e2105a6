/* The error flag keeps the first error until glGetError reads it; then it is GL_NO_ERROR. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 8, 8);
  glEnable(0x1234); /* GL_INVALID_ENUM */
  glLineWidth(-1);  /* GL_INVALID_VALUE */
  log_error("first read");
  GLenum rest = glGetError();
  GLenum again = glGetError();
  log_str("second read is GL_INVALID_VALUE or GL_NO_ERROR",
          rest == GL_INVALID_VALUE || rest == GL_NO_ERROR ? "yes" : case_error_name(rest));
  log_str("third read", case_error_name(again));
  return case_finish();
}
