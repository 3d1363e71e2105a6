/* Binding a context to a second, larger buffer: the image goes there; GL_VIEWPORT is reported. */
#include "case.h"

int main(int argc, char** argv) {
  OSMesaContext ctx = case_init(argc, argv, 32, 32);
  glClearColor(0.3f, 0.3f, 0.3f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  static GLubyte big[64 * 48 * 4];
  OSMesaMakeCurrent(ctx, big, GL_UNSIGNED_BYTE, 64, 48);
  GLint vp[4];
  glGetIntegerv(GL_VIEWPORT, vp);
  log_ints("GL_VIEWPORT after binding 64 x 48", 4, vp);
  glViewport(0, 0, 64, 48);
  case_test_pattern();
  glFinish();
  OSMesaMakeCurrent(ctx, case_buffer(), GL_UNSIGNED_BYTE, 32, 32);
  case_set_image(big, 64, 48, OSMESA_RGBA, GL_UNSIGNED_BYTE, 0, 1);
  return case_finish();
}
