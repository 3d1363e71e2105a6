/* OSMESA_BGRA: the bytes in the user's buffer are B, G, R, A. */
#include "case.h"

int main(int argc, char** argv) {
  case_init_ext(argc, argv, 32, 32, OSMESA_BGRA, GL_UNSIGNED_BYTE, 16, 0, 0);
  glClearColor(1.0f, 0.5f, 0.25f, 0.75f);
  glClear(GL_COLOR_BUFFER_BIT);
  case_pixel_projection();
  glColor4f(0.0f, 0.25f, 1.0f, 0.5f);
  glRectf(8, 8, 24, 24);
  glFinish();
  const GLubyte* p = case_buffer();
  log_bytes("first pixel bytes", 4, p);
  log_bytes("centre pixel bytes", 4, p + (16 * 32 + 16) * 4);
  GLint v;
  OSMesaGetIntegerv(OSMESA_FORMAT, &v);
  log_int("OSMESA_FORMAT", v);
  return case_finish();
}
