/* OSMesaGetColorBuffer returns the user's buffer, its size and format. */
#include "case.h"

int main(int argc, char** argv) {
  OSMesaContext ctx = case_init(argc, argv, 48, 32);
  case_test_pattern();
  glFinish();
  GLint w = 0, h = 0, f = 0;
  void* p = NULL;
  GLboolean ok = OSMesaGetColorBuffer(ctx, &w, &h, &f, &p);
  log_int("OSMesaGetColorBuffer", ok);
  log_ints("width, height, format", 3, (GLint[3]){w, h, f});
  log_int("buffer is the user's", p == case_buffer());
  return case_finish();
}
