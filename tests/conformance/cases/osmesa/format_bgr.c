/* OSMESA_BGR with GL_UNSIGNED_BYTE: each pixel of the user's buffer is B, G, R (3 bytes a pixel).
 */
#include "case.h"

int main(int argc, char** argv) {
  if (!case_init_ext(argc, argv, 64, 48, OSMESA_BGR, GL_UNSIGNED_BYTE, 16, 0, 0))
    return case_finish();
  case_test_pattern();
  glFinish();
  const GLubyte* p = case_buffer();
  log_bytes("bottom-left pixel", 3, p);
  log_bytes("bottom row, second quarter", 3, p + 24 * 3);
  log_bytes("bottom row, last quarter", 3, p + 56 * 3);
  GLint v;
  OSMesaGetIntegerv(OSMESA_FORMAT, &v);
  log_int("OSMESA_FORMAT", v);
  OSMesaGetIntegerv(OSMESA_TYPE, &v);
  log_int("OSMESA_TYPE", v);
  return case_finish();
}
