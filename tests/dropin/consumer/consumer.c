/* A program built against an installed softgl (headers, libraries and
 * either pkg-config or find_package): it must compile, link and render. */
#include <GL/osmesa.h>
#include <stdio.h>
#include <string.h>
#if CONSUMER_USES_GLU
#include <GL/glu.h>
#endif

int main(void) {
  static unsigned char buf[8 * 8 * 4];
  int failures = 0;
  OSMesaContext ctx = OSMesaCreateContext(OSMESA_RGBA, NULL);
  if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, 8, 8)) {
    printf("FAIL: no context\n");
    return 1;
  }
  const char* renderer = (const char*)glGetString(GL_RENDERER);
  if (!renderer || !strstr(renderer, "softgl")) {
    printf("FAIL: GL_RENDERER is %s\n", renderer ? renderer : "(null)");
    ++failures;
  }
  glClearColor(0.0f, 1.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glFinish();
  if (buf[0] != 0 || buf[1] != 0xFF || buf[2] != 0 || buf[3] != 0xFF) {
    printf("FAIL: pixel %02x %02x %02x %02x\n", buf[0], buf[1], buf[2], buf[3]);
    ++failures;
  }
#if CONSUMER_USES_GLU
  if (!gluErrorString(GLU_INVALID_ENUM)) {
    printf("FAIL: gluErrorString\n");
    ++failures;
  }
#endif
  OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
  OSMesaDestroyContext(ctx);
  printf("consumer: %s\n", failures ? "FAILED" : "passed");
  return failures ? 1 : 0;
}
