/* OSMesaGetDepthBuffer: its size, bytes per value, and the values a ramp left in it. */
#include "case.h"

int main(int argc, char** argv) {
  OSMesaContext ctx = case_init_ext(argc, argv, 32, 32, OSMESA_RGBA, GL_UNSIGNED_BYTE, 16, 0, 0);
  glMatrixMode(GL_PROJECTION);
  glOrtho(0, 32, 0, 32, -1, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glBegin(GL_QUADS);
  glColor3f(1, 0, 0);
  glVertex3f(0, 0, 1);
  glVertex3f(32, 0, 1);
  glColor3f(0, 0, 1);
  glVertex3f(32, 32, -1);
  glVertex3f(0, 32, -1);
  glEnd();
  glFinish();
  GLint w = 0, h = 0, bpv = 0;
  void* d = NULL;
  GLboolean ok = OSMesaGetDepthBuffer(ctx, &w, &h, &bpv, &d);
  log_int("OSMesaGetDepthBuffer", ok);
  log_ints("width, height", 2, (GLint[2]){w, h});
  log_int("bytes per value is 2 or 4", bpv == 2 || bpv == 4);
  if (ok && (bpv == 2 || bpv == 4)) { /* the layout of a value is the implementation's */
    unsigned long z[3];
    for (int i = 0; i < 3; ++i) {
      int at = (i == 0 ? 0 : i == 1 ? 16 : 31) * w + 3;
      z[i] = bpv == 2 ? ((const GLushort*)d)[at] : ((const GLuint*)d)[at];
    }
    log_int("depth grows along the ramp (rows 0 < 16 < 31)", z[0] < z[1] && z[1] < z[2]);
  }
  return case_finish();
}
