/* Two contexts, two buffers: each keeps its own state (clear colour, matrices, shade model). */
#include "case.h"

int main(int argc, char** argv) {
  OSMesaContext a = case_init(argc, argv, 64, 32);
  static GLubyte other[32 * 32 * 4];
  OSMesaContext b = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
  glClearColor(0, 0, 0.5f, 1);
  glShadeModel(GL_FLAT);
  OSMesaMakeCurrent(b, other, GL_UNSIGNED_BYTE, 32, 32);
  glClearColor(0.5f, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  GLint v;
  glGetIntegerv(GL_SHADE_MODEL, &v);
  log_int("context B GL_SHADE_MODEL", v);
  OSMesaMakeCurrent(a, case_buffer(), GL_UNSIGNED_BYTE, 64, 32);
  glGetIntegerv(GL_SHADE_MODEL, &v);
  log_int("context A GL_SHADE_MODEL", v);
  glClear(GL_COLOR_BUFFER_BIT);
  case_pixel_projection();
  glBegin(GL_TRIANGLES);
  glColor3f(1, 0, 0);
  glVertex2f(2, 2);
  glColor3f(0, 1, 0);
  glVertex2f(30, 2);
  glColor3f(1, 1, 0);
  glVertex2f(16, 30);
  glEnd();
  glFinish();
  GLubyte* img = case_buffer(); /* copy B's picture into the right half of A's */
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x)
      for (int c = 0; c < 4; ++c) img[(y * 64 + 32 + x) * 4 + c] = other[(y * 32 + x) * 4 + c];
  OSMesaDestroyContext(b);
  log_int("A still current", OSMesaGetCurrentContext() == a);
  return case_finish();
}
