/* OSMesaPixelStore(OSMESA_Y_UP, 0): row 0 of the buffer is the top of the image. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 48);
  OSMesaPixelStore(OSMESA_Y_UP, 0);
  GLint v;
  OSMesaGetIntegerv(OSMESA_Y_UP, &v);
  log_int("OSMESA_Y_UP", v);
  case_test_pattern();
  glFinish();
  log_bytes("first bytes of the buffer", 4, case_buffer());
  case_set_image(case_buffer(), 64, 48, OSMESA_RGBA, GL_UNSIGNED_BYTE, 0, 0);
  return case_finish();
}
