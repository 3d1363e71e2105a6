/* Implementation of case.h: plain C99 + POSIX, no dependency but GL and OSMesa. */
#define _GNU_SOURCE
#include "case.h"

#include <dlfcn.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static struct {
  const char* outdir;
  FILE* log;
  OSMesaContext ctx;
  void* buffer;
  int w, h;
  GLenum format, type;
  unsigned char* image; /* RGBA8, top row first */
  int image_set;
  double t0;
} g;

static double now_ms(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec * 1e3 + (double)ts.tv_nsec * 1e-6;
}

static void die(const char* msg) {
  fprintf(stderr, "case: %s\n", msg);
  exit(2);
}

static int bytes_per_pixel(GLenum format, GLenum type) {
  if (format == OSMESA_RGB_565) return 2;
  int channels = (format == OSMESA_RGB || format == OSMESA_BGR) ? 3 : 4;
  if (type == GL_FLOAT) return channels * 4;
  if (type == GL_UNSIGNED_SHORT) return channels * 2;
  return channels;
}

static void open_log(int argc, char** argv) {
  g.outdir = argc > 1 ? argv[1] : ".";
  char path[4096];
  snprintf(path, sizeof path, "%s/log.txt", g.outdir);
  g.log = fopen(path, "w");
  if (!g.log) die("cannot open log.txt in the output directory");
  setvbuf(g.log, NULL, _IOLBF, 0); /* a crashing case still leaves its log */
}

static void log_library(void) {
  /* Which shared object really provides the OSMesa API: proves which implementation ran. */
  Dl_info info;
  void* sym = dlsym(RTLD_DEFAULT, "OSMesaMakeCurrent");
  if (sym && dladdr(sym, &info) && info.dli_fname)
    fprintf(g.log, "# library: %s\n", info.dli_fname);
}

OSMesaContext case_init(int argc, char** argv, int w, int h) {
  return case_init_ext(argc, argv, w, h, OSMESA_RGBA, GL_UNSIGNED_BYTE, 24, 0, 0);
}

OSMesaContext case_init_ext(int argc, char** argv, int w, int h, GLenum format, GLenum type,
                            GLint depth_bits, GLint stencil_bits, GLint accum_bits) {
  open_log(argc, argv);
  log_library();
  g.w = w;
  g.h = h;
  g.format = format;
  g.type = type;
  g.image = calloc((size_t)w * (size_t)h, 4);
  g.buffer = calloc((size_t)w * (size_t)h, (size_t)bytes_per_pixel(format, type));
  if (!g.image || !g.buffer) die("out of memory");
  g.ctx = OSMesaCreateContextExt(format, depth_bits, stencil_bits, accum_bits, NULL);
  if (!g.ctx) {
    fprintf(g.log, "OSMesaCreateContextExt: NULL\n");
    return NULL;
  }
  if (!OSMesaMakeCurrent(g.ctx, g.buffer, type, w, h)) {
    fprintf(g.log, "OSMesaMakeCurrent: GL_FALSE\n");
    OSMesaDestroyContext(g.ctx);
    g.ctx = NULL;
    return NULL;
  }
  fprintf(g.log, "# GL_RENDERER: %s\n", (const char*)glGetString(GL_RENDERER));
  fprintf(g.log, "# GL_VERSION: %s\n", (const char*)glGetString(GL_VERSION));
  glDisable(GL_DITHER); /* dithering is implementation-dependent (spec 4.1.9) */
  GLint bits[4];
  glGetIntegerv(GL_RED_BITS, &bits[0]);
  glGetIntegerv(GL_GREEN_BITS, &bits[1]);
  glGetIntegerv(GL_BLUE_BITS, &bits[2]);
  glGetIntegerv(GL_ALPHA_BITS, &bits[3]);
  log_ints("GL_RGBA_BITS", 4, bits);
  glGetIntegerv(GL_DEPTH_BITS, &bits[0]);
  log_int("GL_DEPTH_BITS", bits[0]);
  glGetIntegerv(GL_STENCIL_BITS, &bits[0]);
  log_int("GL_STENCIL_BITS", bits[0]);
  g.t0 = now_ms();
  return g.ctx;
}

void* case_buffer(void) {
  return g.buffer;
}
int case_width(void) {
  return g.w;
}
int case_height(void) {
  return g.h;
}

static unsigned char unorm8_from_float(float f) {
  if (!(f > 0.0f)) return 0;
  if (f >= 1.0f) return 255;
  return (unsigned char)(f * 255.0f + 0.5f);
}

static void pixel_to_rgba(const unsigned char* p, GLenum format, GLenum type, unsigned char* o) {
  if (format == OSMESA_RGB_565) {
    unsigned v = *(const unsigned short*)p;
    o[0] = (unsigned char)(((v >> 11) & 31u) * 255u / 31u);
    o[1] = (unsigned char)(((v >> 5) & 63u) * 255u / 63u);
    o[2] = (unsigned char)((v & 31u) * 255u / 31u);
    o[3] = 255;
    return;
  }
  int n = (format == OSMESA_RGB || format == OSMESA_BGR) ? 3 : 4;
  unsigned char c[4] = {0, 0, 0, 255};
  for (int i = 0; i < n; ++i) {
    if (type == GL_FLOAT)
      c[i] = unorm8_from_float(((const float*)p)[i]);
    else if (type == GL_UNSIGNED_SHORT)
      c[i] = (unsigned char)(((const unsigned short*)p)[i] >> 8);
    else
      c[i] = p[i];
  }
  static const int order_rgba[4] = {0, 1, 2, 3}, order_bgra[4] = {2, 1, 0, 3},
                   order_argb[4] = {1, 2, 3, 0}, order_bgr[4] = {2, 1, 0, 3};
  const int* ord = order_rgba;
  if (format == OSMESA_BGRA)
    ord = order_bgra;
  else if (format == OSMESA_ARGB)
    ord = order_argb;
  else if (format == OSMESA_BGR)
    ord = order_bgr;
  for (int i = 0; i < 4; ++i) o[i] = c[ord[i]];
  if (n == 3) o[3] = 255;
}

void case_set_image(const void* buf, int w, int h, GLenum format, GLenum type, int row_length,
                    int y_up) {
  if (w != g.w || h != g.h) {
    free(g.image);
    g.image = calloc((size_t)w * (size_t)h, 4);
    if (!g.image) die("out of memory");
    g.w = w;
    g.h = h;
  }
  int bpp = bytes_per_pixel(format, type);
  size_t stride = (size_t)(row_length > 0 ? row_length : w) * (size_t)bpp;
  for (int y = 0; y < h; ++y) {
    const unsigned char* src = (const unsigned char*)buf + stride * (size_t)y;
    int out_row = y_up ? h - 1 - y : y;
    for (int x = 0; x < w; ++x)
      pixel_to_rgba(src + (size_t)x * (size_t)bpp, format, type,
                    g.image + ((size_t)out_row * (size_t)w + (size_t)x) * 4);
  }
  g.image_set = 1;
}

int case_finish(void) {
  if (g.ctx) {
    glFinish();
    fprintf(g.log, "# draw_ms: %.3f\n", now_ms() - g.t0);
    log_all_errors("at finish");
    if (!g.image_set) case_set_image(g.buffer, g.w, g.h, g.format, g.type, 0, 1);
    OSMesaDestroyContext(g.ctx);
  }
  char path[4096];
  snprintf(path, sizeof path, "%s/image.pam", g.outdir);
  FILE* f = fopen(path, "wb");
  if (!f) die("cannot write image.pam");
  fprintf(f, "P7\nWIDTH %d\nHEIGHT %d\nDEPTH 4\nMAXVAL 255\nTUPLTYPE RGB_ALPHA\nENDHDR\n", g.w,
          g.h);
  fwrite(g.image, 4, (size_t)g.w * (size_t)g.h, f);
  fclose(f);
  fclose(g.log);
  free(g.image);
  free(g.buffer);
  return 0;
}

/* --- log ------------------------------------------------------------------------------- */

void log_int(const char* name, GLint v) {
  fprintf(g.log, "%s: %d\n", name, (int)v);
}

void log_ints(const char* name, int n, const GLint* v) {
  fprintf(g.log, "%s:", name);
  for (int i = 0; i < n; ++i) fprintf(g.log, " %d", (int)v[i]);
  fputc('\n', g.log);
}

void log_float(const char* name, GLfloat v) {
  log_floats(name, 1, &v);
}

void log_floats(const char* name, int n, const GLfloat* v) {
  fprintf(g.log, "%s:", name);
  for (int i = 0; i < n; ++i) fprintf(g.log, " %.6g", (double)v[i]);
  fputc('\n', g.log);
}

void log_doubles(const char* name, int n, const GLdouble* v) {
  fprintf(g.log, "%s:", name);
  for (int i = 0; i < n; ++i) fprintf(g.log, " %.6g", v[i]);
  fputc('\n', g.log);
}

void log_bytes(const char* name, int n, const GLubyte* v) {
  fprintf(g.log, "%s:", name);
  for (int i = 0; i < n; ++i) fprintf(g.log, " %u", (unsigned)v[i]);
  fputc('\n', g.log);
}

void log_str(const char* name, const char* s) {
  fprintf(g.log, "%s: %s\n", name, s ? s : "(null)");
}

const char* case_error_name(GLenum e) {
  switch (e) {
    case GL_NO_ERROR:
      return "GL_NO_ERROR";
    case GL_INVALID_ENUM:
      return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE:
      return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION:
      return "GL_INVALID_OPERATION";
    case GL_STACK_OVERFLOW:
      return "GL_STACK_OVERFLOW";
    case GL_STACK_UNDERFLOW:
      return "GL_STACK_UNDERFLOW";
    case GL_OUT_OF_MEMORY:
      return "GL_OUT_OF_MEMORY";
    default:
      return "unknown error";
  }
}

GLenum log_error(const char* what) {
  GLenum e = glGetError();
  fprintf(g.log, "error %s: %s\n", what, case_error_name(e));
  return e;
}

void log_all_errors(const char* what) {
  GLenum e;
  int n = 0;
  while ((e = glGetError()) != GL_NO_ERROR && n < 8) {
    fprintf(g.log, "error %s: %s\n", what, case_error_name(e));
    ++n;
  }
  if (n == 0) fprintf(g.log, "error %s: GL_NO_ERROR\n", what);
}

/* --- geometry -------------------------------------------------------------------------- */

void case_sphere(int slices, int stacks) {
  const double pi = 3.14159265358979323846;
  for (int i = 0; i < stacks; ++i) {
    double t0 = pi * i / stacks, t1 = pi * (i + 1) / stacks;
    glBegin(GL_QUAD_STRIP);
    for (int j = 0; j <= slices; ++j) {
      double p = 2.0 * pi * j / slices;
      for (int k = 0; k < 2; ++k) {
        double t = k ? t0 : t1;
        GLfloat x = (GLfloat)(sin(t) * cos(p)), y = (GLfloat)cos(t), z = (GLfloat)(sin(t) * sin(p));
        glNormal3f(x, y, z);
        glVertex3f(x, y, z);
      }
    }
    glEnd();
  }
}

void case_grid(int n) {
  glNormal3f(0.0f, 0.0f, 1.0f);
  for (int j = 0; j < n; ++j) {
    GLfloat y0 = -1.0f + 2.0f * (GLfloat)j / (GLfloat)n;
    GLfloat y1 = -1.0f + 2.0f * (GLfloat)(j + 1) / (GLfloat)n;
    glBegin(GL_QUAD_STRIP);
    for (int i = 0; i <= n; ++i) {
      GLfloat x = -1.0f + 2.0f * (GLfloat)i / (GLfloat)n;
      glVertex2f(x, y1);
      glVertex2f(x, y0);
    }
    glEnd();
  }
}

void case_pixel_projection(void) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, (GLdouble)g.w, 0.0, (GLdouble)g.h, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

void case_unit_projection(void) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-1.2, 1.2, -1.2, 1.2, -2.0, 2.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

void case_flat_and_smooth(void (*draw)(void)) {
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  glShadeModel(GL_FLAT);
  draw();
  glTranslatef((GLfloat)(g.w / 2), 0.0f, 0.0f);
  glShadeModel(GL_SMOOTH);
  draw();
}

void case_lighting_stage(void) {
  static const GLfloat black[4] = {0.0f, 0.0f, 0.0f, 1.0f};
  case_unit_projection();
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, black);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, black);
  glLightfv(GL_LIGHT0, GL_SPECULAR, black);
}

void case_test_pattern(void) {
  float w = (float)g.w, h = (float)g.h;
  case_pixel_projection();
  glClearColor(0.2f, 0.2f, 0.2f, 0.5f);
  glClear(GL_COLOR_BUFFER_BIT);
  static const GLfloat quad_colours[4][4] = {
      {1, 0, 0, 1}, {0, 1, 0, 0.75f}, {0, 0, 1, 0.5f}, {1, 1, 1, 0.25f}};
  for (int i = 0; i < 4; ++i) { /* along the bottom: tells rows and channel order apart */
    glColor4fv(quad_colours[i]);
    glRectf(w * (float)i / 4.0f, 0.0f, w * (float)(i + 1) / 4.0f, h / 4.0f);
  }
  glBegin(GL_TRIANGLES);
  glColor4f(1, 0, 0, 1);
  glVertex2f(w * 0.1f, h * 0.35f);
  glColor4f(0, 1, 0, 1);
  glVertex2f(w * 0.9f, h * 0.4f);
  glColor4f(0, 0, 1, 1);
  glVertex2f(w * 0.3f, h * 0.95f);
  glEnd();
}
