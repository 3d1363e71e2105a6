/* An unmodified OSMesa program: links only libOSMesa.so.8. */
#include "dropin_common.h"

enum { W = 64, H = 48 };

int main(void) {
  static unsigned char buf[W * H * 4];
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
  check(ctx != NULL, "OSMesaCreateContextExt");
  if (!ctx) return finish("osmesa_only");
  check(OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H), "OSMesaMakeCurrent");
  checkRunsOnSoftgl();
  check(OSMesaGetCurrentContext() == ctx, "OSMesaGetCurrentContext");
  check(OSMesaGetProcAddress("glClear") == (OSMESAproc)&glClear,
        "OSMesaGetProcAddress(\"glClear\") is the glClear the program calls");
  check(OSMesaGetProcAddress("glNoSuchCall") == NULL, "an unknown name gives NULL");

  /* The clear colour lands in the user's buffer ... */
  glClearColor(0.2f, 0.4f, 0.6f, 0.8f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glFinish();
  check(countPixels(buf, W, H, 0x33, 0x66, 0x99, 0xCC) == W * H, "glClear fills the buffer");

  /* ... and so does a triangle: a red one over the left half, bottom up. */
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, W, 0, H, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glColor3f(1, 0, 0);
  glBegin(GL_TRIANGLES);
  glVertex2f(0, 0);
  glVertex2f(W / 2, 0);
  glVertex2f(0, H);
  glEnd();
  glFinish();
  check(buf[0] == 0xFF && buf[1] == 0 && buf[2] == 0, "the triangle covers the bottom-left pixel");
  {
    const unsigned char* topRight = buf + 4 * (W * H - 1);
    check(topRight[0] == 0x33 && topRight[1] == 0x66, "the top-right pixel keeps the clear colour");
  }
  check(glGetError() == GL_NO_ERROR, "no GL error");

  OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
  OSMesaDestroyContext(ctx);
  return finish("osmesa_only");
}
