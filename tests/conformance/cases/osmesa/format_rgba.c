/* OSMESA_RGBA with GL_UNSIGNED_BYTE: each pixel of the user's buffer is R, G, B, A. */
#include "case.h"

int main(int argc, char** argv) {
  if (!case_init_ext(argc, argv, 64, 48, OSMESA_RGBA, GL_UNSIGNED_BYTE, 16, 0, 0))
    return case_finish();
  case_test_pattern();
  glFinish();
  const GLubyte* p = case_buffer();
  log_bytes("bottom-left pixel", 4, p);
  log_bytes("bottom row, second quarter", 4, p + 24 * 4);
  log_bytes("bottom row, last quarter", 4, p + 56 * 4);
  GLint v;
  OSMesaGetIntegerv(OSMESA_FORMAT, &v);
  log_int("OSMESA_FORMAT", v);
  OSMesaGetIntegerv(OSMESA_TYPE, &v);
  log_int("OSMESA_TYPE", v);
  return case_finish();
}
