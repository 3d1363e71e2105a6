/* OSMesaGetIntegerv and OSMesaGetCurrentContext report what OSMesaMakeCurrent was given. */
#include "case.h"

int main(int argc, char** argv) {
  OSMesaContext ctx = case_init(argc, argv, 40, 24);
  GLint v;
  static const GLint names[6] = {OSMESA_WIDTH, OSMESA_HEIGHT,     OSMESA_FORMAT,
                                 OSMESA_TYPE,  OSMESA_ROW_LENGTH, OSMESA_Y_UP};
  for (int i = 0; i < 6; ++i) {
    OSMesaGetIntegerv(names[i], &v);
    log_int(i == 0   ? "OSMESA_WIDTH"
            : i == 1 ? "OSMESA_HEIGHT"
            : i == 2 ? "OSMESA_FORMAT"
            : i == 3 ? "OSMESA_TYPE"
            : i == 4 ? "OSMESA_ROW_LENGTH"
                     : "OSMESA_Y_UP",
            v);
  }
  OSMesaGetIntegerv(OSMESA_MAX_WIDTH, &v);
  log_int("OSMESA_MAX_WIDTH >= 4096", v >= 4096);
  log_int("current context is ours", OSMesaGetCurrentContext() == ctx);
  GLint vp[4];
  glGetIntegerv(GL_VIEWPORT, vp);
  log_ints("GL_VIEWPORT after the first OSMesaMakeCurrent", 4, vp);
  case_test_pattern();
  return case_finish();
}
