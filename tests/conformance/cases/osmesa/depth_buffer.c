/* OSMesaGetDepthBuffer: its size, bytes per value (Mesa: 2 for a 16-bit depth buffer), and the
   values a ramp left in it, read again after more drawing and glFinish. */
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
  log_int("bytes per value", bpv);
  if (ok && bpv == 2) {
    const GLushort* z = (const GLushort*)d;
    log_ints("depth at rows 0, 16, 31", 3, (GLint[3]){z[3], z[16 * w + 3], z[31 * w + 3]});
    /* The pointer keeps showing the buffer: clear it to 0.25, finish, read it again. */
    glClearDepth(0.25);
    glClear(GL_DEPTH_BUFFER_BIT);
    glFinish();
    log_int("after clearing to 0.25", z[5 * w + 7]);
  }
  return case_finish();
}
