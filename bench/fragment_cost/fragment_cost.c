/* Instruction cost per pixel of the fragment stages, for callgrind:
 *   fragment_cost MODE LAYERS
 * draws LAYERS full-screen quads on a 256x256 RGBA8 OSMesa buffer. MODE "plain" draws them
 * with every fragment operation off; "blendfog" with GL_BLEND (SRC_ALPHA,
 * ONE_MINUS_SRC_ALPHA) and GL_FOG (GL_EXP, per pixel) on; "disabled" sets up the blend and
 * fog state but leaves both disabled (must cost what "plain" costs); "fognicest" and
 * "fogfastest" turn on GL_EXP fog alone under each GL_FOG_HINT (per pixel, per vertex);
 * "smoothnicest" and "smoothfastest" turn on GL_POLYGON_SMOOTH alone under each
 * GL_POLYGON_SMOOTH_HINT (exact coverage, separable estimate). The per-pixel figure is
 * (Ir(LAYERS = n) - Ir(LAYERS = 0)) / (n * 256 * 256), which removes the fixed start-up. */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { kSize = 256 };

int main(int argc, char** argv) {
  if (argc != 3) {
    fprintf(stderr,
            "usage: %s plain|blendfog|disabled|fognicest|fogfastest|smoothnicest|smoothfastest "
            "LAYERS\n",
            argv[0]);
    return 2;
  }
  const int layers = atoi(argv[2]);
  static unsigned char buffer[kSize * kSize * 4];
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
  if (!ctx || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, kSize, kSize)) return 1;
  glMatrixMode(GL_PROJECTION);
  glOrtho(0, kSize, 0, kSize, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glDisable(GL_DITHER);
  const int blendfog = strcmp(argv[1], "blendfog") == 0;
  if (blendfog || strcmp(argv[1], "disabled") == 0) {
    static const GLfloat fogColor[4] = {0.5f, 0.5f, 0.6f, 1};
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glFogi(GL_FOG_MODE, GL_EXP);
    glFogf(GL_FOG_DENSITY, 0.5f);
    glFogfv(GL_FOG_COLOR, fogColor);
    glHint(GL_FOG_HINT, GL_NICEST);
  }
  if (blendfog) {
    glEnable(GL_BLEND);
    glEnable(GL_FOG);
  }
  const char* const fog = strncmp(argv[1], "fog", 3) == 0 ? argv[1] + 3 : NULL;
  const char* const smooth = strncmp(argv[1], "smooth", 6) == 0 ? argv[1] + 6 : NULL;
  if (fog) {
    glFogi(GL_FOG_MODE, GL_EXP);
    glFogf(GL_FOG_DENSITY, 0.5f);
    glHint(GL_FOG_HINT, strcmp(fog, "fastest") == 0 ? GL_FASTEST : GL_NICEST);
    glEnable(GL_FOG);
  }
  if (smooth) {
    glHint(GL_POLYGON_SMOOTH_HINT, strcmp(smooth, "fastest") == 0 ? GL_FASTEST : GL_NICEST);
    glEnable(GL_POLYGON_SMOOTH);
  }
  for (int i = 0; i < layers; ++i) {
    glBegin(GL_QUADS);
    glColor4f(1, 0.5f, 0.25f, 0.5f);
    glVertex3f(0, 0, 0.5f);
    glColor4f(0.25f, 1, 0.5f, 0.5f);
    glVertex3f(kSize, 0, 0.5f);
    glColor4f(0.5f, 0.25f, 1, 0.5f);
    glVertex3f(kSize, kSize, -0.5f);
    glColor4f(1, 1, 0.25f, 0.5f);
    glVertex3f(0, kSize, -0.5f);
    glEnd();
  }
  glFinish();
  printf("%s %d layers: pixel(128,128) = %d %d %d %d\n", argv[1], layers,
         buffer[(128 * kSize + 128) * 4], buffer[(128 * kSize + 128) * 4 + 1],
         buffer[(128 * kSize + 128) * 4 + 2], buffer[(128 * kSize + 128) * 4 + 3]);
  OSMesaDestroyContext(ctx);
  return 0;
}
