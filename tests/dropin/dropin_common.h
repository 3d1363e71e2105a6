/* Checks shared by the drop-in programs. They are compiled against Mesa's
 * headers and linked against Mesa's libraries, exactly as a user's program
 * is, and run with LD_LIBRARY_PATH pointing at softgl's build/lib. */
#ifndef DROPIN_COMMON_H
#define DROPIN_COMMON_H

#define _GNU_SOURCE
#include <GL/osmesa.h>
#include <dlfcn.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int dropinFailures = 0;

static inline void check(int ok, const char* what, ...) {
  va_list ap;
  va_start(ap, what);
  printf("%s: ", ok ? "ok  " : "FAIL");
  vprintf(what, ap);
  printf("\n");
  va_end(ap);
  if (!ok) ++dropinFailures;
}

/* How many mapped files of this process have `needle` in their path. */
static inline int mappedObjects(const char* needle) {
  FILE* maps = fopen("/proc/self/maps", "r");
  char line[4096], last[4096] = "";
  int count = 0;
  if (!maps) return -1;
  while (fgets(line, sizeof line, maps)) {
    const char* path = strchr(line, '/');
    if (!path || !strstr(path, needle)) continue;
    if (strcmp(path, last) != 0) ++count; /* one object maps several segments */
    snprintf(last, sizeof last, "%s", path);
  }
  fclose(maps);
  return count;
}

/* ISO C has no cast between function and object pointers; dlsym and dladdr
 * need one, so the bits are copied. */
typedef void (*AnyFn)(void);
static inline void* fnAddress(AnyFn f) {
  void* p;
  memcpy(&p, &f, sizeof p);
  return p;
}
static inline AnyFn fnAt(void* p) {
  AnyFn f;
  memcpy(&f, &p, sizeof f);
  return f;
}

/* The file that defines the function at `address`. */
static inline const char* objectOf(const void* address) {
  Dl_info info;
  if (!dladdr(address, &info) || !info.dli_fname) return "(unknown)";
  return info.dli_fname;
}

/* Checks that the process runs on softgl, not on Mesa. */
static inline void checkRunsOnSoftgl(void) {
  const char* renderer = (const char*)glGetString(GL_RENDERER);
  check(renderer && strstr(renderer, "softgl"), "GL_RENDERER \"%s\" names softgl",
        renderer ? renderer : "(null)");
  check(mappedObjects("libsoftgl.so.0") == 1, "libsoftgl.so.0 is mapped once (%d)",
        mappedObjects("libsoftgl.so.0"));
  check(mappedObjects("x86_64-linux-gnu/libOSMesa") == 0 &&
            mappedObjects("x86_64-linux-gnu/libGL.so") == 0 && mappedObjects("libGLX_mesa") == 0 &&
            mappedObjects("libgallium") == 0,
        "none of Mesa's libOSMesa, libGL or drivers is mapped");
  check(strstr(objectOf(fnAddress((AnyFn)&glClear)), "libsoftgl.so.0") != NULL,
        "glClear is defined by %s", objectOf(fnAddress((AnyFn)&glClear)));
  check(strstr(objectOf(fnAddress((AnyFn)&OSMesaMakeCurrent)), "libsoftgl.so.0") != NULL,
        "OSMesaMakeCurrent is defined by %s", objectOf(fnAddress((AnyFn)&OSMesaMakeCurrent)));
}

/* Counts the RGBA pixels of buf (w x h) equal to r, g, b, a. */
static inline int countPixels(const unsigned char* buf, int w, int h, int r, int g, int b, int a) {
  int n = 0;
  for (int i = 0; i < w * h; ++i)
    if (buf[4 * i] == r && buf[4 * i + 1] == g && buf[4 * i + 2] == b && buf[4 * i + 3] == a) ++n;
  return n;
}

static inline int finish(const char* program) {
  printf("%s: %s\n", program, dropinFailures ? "FAILED" : "passed");
  return dropinFailures ? 1 : 0;
}

#endif
