/* OSMESA_RGBA with GL_FLOAT: the buffer holds four floats a pixel. */
#include "case.h"

int main(int argc, char** argv) {
  if (!case_init_ext(argc, argv, 64, 48, OSMESA_RGBA, GL_FLOAT, 16, 0, 0)) return case_finish();
  case_test_pattern();
  glFinish();
  const GLfloat* p = case_buffer();
  log_floats("bottom-left pixel", 4, p);
  log_floats("bottom row, last quarter", 4, p + 56 * 4);
  log_floats("top-left pixel (the clear colour)", 4, p + 47 * 64 * 4);
  return case_finish();
}
