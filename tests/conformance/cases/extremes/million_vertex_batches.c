/* One glBegin/glEnd of 1,000,000 GL_POINTS and one of 1,000,000 GL_LINE_STRIP vertices: an
 * implementation must draw them without its memory following the batch (softgl draws a batch
 * in pieces of 4096 vertices). The points step through the pixel centres of the left half
 * (each pixel is overwritten many times, the last point wins); the strip zig-zags along the
 * rows of the right half in 1-pixel segments, flat shaded (the provoking vertex is each
 * segment's second). Then a stippled strip of 9,000 vertices over the same path: its stipple
 * counter must run on across the whole strip (GL 1.5 §3.4.2), here across two of softgl's
 * pieces. (Mesa 22.3 restarts a strip when its vertex buffer fills, after 10,922 vertices of
 * this size, and resets the stipple there; a longer stippled strip would show that.) The peak
 * resident memory is logged as a comment (not compared). */
#include <stdio.h>
#include <sys/resource.h>

#include "case.h"

enum { W = 128, H = 64, N = 1000000 };

static void colour_of(long i) {
  glColor3ub((GLubyte)(i * 7), (GLubyte)(i >> 5), (GLubyte)(i >> 13));
}

static void strip(long n, long shade) {
  glBegin(GL_LINE_STRIP);
  for (long i = 0; i < n; ++i) {
    const long row = (i / 60) % 60, k = i % 60;
    const long col = (i / 60) % 2 ? 59 - k : k;
    colour_of(i + shade);
    glVertex2f(66.25f + (float)col, 2.5f + (float)row);
  }
  glEnd();
}

int main(int argc, char** argv) {
  case_init(argc, argv, W, H);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  glShadeModel(GL_FLAT);

  glBegin(GL_POINTS);
  for (long i = 0; i < N; ++i) {
    colour_of(i);
    glVertex2f(0.5f + (float)(i % 64), 0.5f + (float)((i / 64) % H));
  }
  glEnd();
  log_error("after the points");

  /* Rows y = 2.5 .. 61.5 of x = 66.25 .. 125.25, alternately rightwards and leftwards. */
  strip(N, 0);
  log_error("after the line strip");
  glEnable(GL_LINE_STIPPLE);
  glLineStipple(1, 0x3F0F);
  strip(9000, 3);
  log_error("after the stippled strip");

  struct rusage ru;
  getrusage(RUSAGE_SELF, &ru);
  char kb[32];
  snprintf(kb, sizeof kb, "%ld", ru.ru_maxrss);
  log_str("# maxrss_kb", kb);
  return case_finish();
}
