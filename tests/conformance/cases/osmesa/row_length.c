/* OSMESA_ROW_LENGTH 64 on a 40-pixel-wide image: rows are 64 pixels apart, the rest untouched. */
#include <string.h>
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 32);
  static GLubyte buf[64 * 32 * 4];
  memset(buf, 0x80, sizeof buf);
  OSMesaMakeCurrent(OSMesaGetCurrentContext(), buf, GL_UNSIGNED_BYTE, 40, 32);
  OSMesaPixelStore(OSMESA_ROW_LENGTH, 64);
  GLint v;
  OSMesaGetIntegerv(OSMESA_ROW_LENGTH, &v);
  log_int("OSMESA_ROW_LENGTH", v);
  OSMesaGetIntegerv(OSMESA_WIDTH, &v);
  log_int("OSMESA_WIDTH", v);
  glViewport(0, 0, 40, 32);
  case_test_pattern(); /* in the case's 64-wide coordinates: the right part falls outside */
  glFinish();
  case_set_image(buf, 64, 32, OSMESA_RGBA, GL_UNSIGNED_BYTE, 64, 1);
  return case_finish();
}
