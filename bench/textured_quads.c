/* The fill-bound texturing scene of issue 4, as an ordinary OSMesa program so that the
 * same binary runs on Mesa (llvmpipe, softpipe) and on softgl (LD_LIBRARY_PATH):
 * 100 screen-sized quads at 640x480, a 256x256 RGBA8 mipmapped texture under
 * GL_LINEAR_MIPMAP_LINEAR, texcoords repeating 6 times (minified, lambda ~1.3),
 * GL_MODULATE with a white colour, slightly tilted so the quads are in perspective.
 *
 *   textured_quads [nicest|fastest] [frames] [trilinear|nearest] [quads (100)]
 *   prints: ms per frame (median of frames). `nearest` samples GL_NEAREST with GL_REPEAT
 *   (the cheapest sampler) instead of GL_LINEAR_MIPMAP_LINEAR.
 */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

enum { W = 640, H = 480 };

static double now_ms(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec * 1e3 + (double)ts.tv_nsec / 1e6;
}

static int cmp(const void* a, const void* b) {
  const double x = *(const double*)a, y = *(const double*)b;
  return x < y ? -1 : x > y;
}

int main(int argc, char** argv) {
  const int fastest = argc > 1 && strcmp(argv[1], "fastest") == 0;
  const int frames = argc > 2 ? atoi(argv[2]) : 5;
  const int nearest = argc > 3 && strcmp(argv[3], "nearest") == 0;
  const int quads = argc > 4 ? atoi(argv[4]) : 100; /* fewer for callgrind */
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
  static unsigned char buffer[W * H * 4];
  if (!ctx || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, W, H)) return 1;
  static unsigned char img[256 * 256 * 4];
  for (int level = 0, n = 256; n >= 1; ++level, n /= 2) {
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        unsigned char* t = img + 4 * (j * n + i);
        t[0] = (unsigned char)(i * 255 / n);
        t[1] = (unsigned char)(j * 255 / n);
        t[2] = (unsigned char)((((i * 8 / n) + (j * 8 / n)) & 1) ? 255 : 40);
        t[3] = 255;
      }
    glTexImage2D(GL_TEXTURE_2D, level, GL_RGBA8, n, n, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
  }
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER,
                  nearest ? GL_NEAREST : GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, nearest ? GL_NEAREST : GL_LINEAR);
  glEnable(GL_TEXTURE_2D);
  glHint(GL_PERSPECTIVE_CORRECTION_HINT, fastest ? GL_FASTEST : GL_NICEST);
  glMatrixMode(GL_PROJECTION);
  glFrustum(-1, 1, -0.75, 0.75, 1, 10);
  glMatrixMode(GL_MODELVIEW);
  glTranslatef(0, 0, -1.5f);
  glRotatef(20, 1, 0, 0);
  double* t = malloc(sizeof(double) * (size_t)frames);
  for (int f = 0; f < frames; ++f) {
    const double t0 = now_ms();
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_QUADS);
    for (int q = 0; q < quads; ++q) {
      const float o = (float)q * 0.01f;
      glColor3f(1, 1, 1);
      glTexCoord2f(o, 0);
      glVertex2f(-1.6f, -1.6f);
      glTexCoord2f(6 + o, 0);
      glVertex2f(1.6f, -1.6f);
      glTexCoord2f(6 + o, 6);
      glVertex2f(1.6f, 1.6f);
      glTexCoord2f(o, 6);
      glVertex2f(-1.6f, 1.6f);
    }
    glEnd();
    glFinish();
    t[f] = now_ms() - t0;
  }
  qsort(t, (size_t)frames, sizeof(double), cmp);
  unsigned long sum = 0;
  for (int i = 0; i < W * H * 4; ++i) sum += buffer[i];
  printf("%.1f ms/frame (median of %d), checksum %lu\n", t[frames / 2], frames, sum);
  free(t);
  OSMesaDestroyContext(ctx);
  return 0;
}
