/* OSMESA_RGB_565 with GL_UNSIGNED_SHORT_5_6_5: each pixel of the user's buffer is one 5-6-5 short.
 */
#include "case.h"

int main(int argc, char** argv) {
  if (!case_init_ext(argc, argv, 64, 48, OSMESA_RGB_565, GL_UNSIGNED_SHORT_5_6_5, 16, 0, 0))
    return case_finish();
  case_test_pattern();
  glFinish();
  const GLubyte* p = case_buffer();
  log_bytes("bottom-left pixel", 2, p);
  log_bytes("bottom row, second quarter", 2, p + 24 * 2);
  log_bytes("bottom row, last quarter", 2, p + 56 * 2);
  GLint v;
  OSMesaGetIntegerv(OSMESA_FORMAT, &v);
  log_int("OSMESA_FORMAT", v);
  OSMesaGetIntegerv(OSMESA_TYPE, &v);
  log_int("OSMESA_TYPE", v);
  return case_finish();
}
