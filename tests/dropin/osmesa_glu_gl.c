/* An OSMesa program that also uses the system GLU. Built twice:
 * - DROPIN_LINKS_LIBGL=1: it links libGL.so.1 too (as programs do whose GLU
 *   pulls in libGL.so.1), so both drop-in names are loaded; they must lead to
 *   one implementation and one GL state.
 * - DROPIN_LINKS_LIBGL=0: only libOSMesa.so.8 and the system GLU, whose GL
 *   calls go to glvnd's libOpenGL.so.0 on this system unless libOSMesa.so.8
 *   comes first in the lookup order. */
#include "dropin_common.h" /* first: it defines _GNU_SOURCE */

#include <GL/glu.h>

enum { W = 32, H = 32 };

typedef void (*ClearColorFn)(GLclampf, GLclampf, GLclampf, GLclampf);
typedef void (*ClearFn)(GLbitfield);
typedef void (*GetDoublevFn)(GLenum, GLdouble*);

/* The library the GL calls below are looked up in. */
static const char* const kGL = DROPIN_LINKS_LIBGL ? "libGL.so.1" : "libOSMesa.so.8";

static void* symbolOf(const char* library, const char* name) {
  void* handle = dlopen(library, RTLD_LAZY | RTLD_NOLOAD);
  return handle ? dlsym(handle, name) : NULL;
}

int main(void) {
  static unsigned char buf[W * H * 4];
  OSMesaContext ctx = OSMesaCreateContext(OSMESA_RGBA, NULL);
  check(ctx != NULL, "OSMesaCreateContext");
  if (!ctx) return finish(DROPIN_LINKS_LIBGL ? "osmesa_glu_gl" : "osmesa_glu");
  check(OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H), "OSMesaMakeCurrent");
  checkRunsOnSoftgl();
  check(mappedObjects("libGL.so.1") == DROPIN_LINKS_LIBGL, "%d libGL.so.1 loaded (%d)",
        DROPIN_LINKS_LIBGL, mappedObjects("libGL.so.1"));

  /* The same function whichever name it is looked up under. */
  void* viaGL = symbolOf(kGL, "glClearColor");
  void* viaOSMesa = symbolOf("libOSMesa.so.8", "glClearColor");
  check(viaGL != NULL && viaGL == viaOSMesa && viaGL == fnAddress((AnyFn)&glClearColor),
        "glClearColor through %s, libOSMesa.so.8 and the program is one function (%s)", kGL,
        objectOf(viaGL));

  /* A context made through libOSMesa, state set through libGL.so.1. */
  ClearColorFn clearColor = (ClearColorFn)fnAt(viaGL);
  ClearFn clear = (ClearFn)fnAt(symbolOf(kGL, "glClear"));
  check(clear != NULL, "glClear through %s", kGL);
  if (clearColor && clear) {
    clearColor(0.0f, 0.4f, 0.2f, 1.0f);
    clear(GL_COLOR_BUFFER_BIT);
    glFinish();
    check(countPixels(buf, W, H, 0x00, 0x66, 0x33, 0xFF) == W * H,
          "glClear through %s clears the OSMesa buffer", kGL);
  }

  /* GLU's own GL calls reach the current OSMesa context. */
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluOrtho2D(0.0, 4.0, 0.0, 8.0);
  {
    GLdouble m[16];
    GetDoublevFn getDoublev = (GetDoublevFn)fnAt(symbolOf(kGL, "glGetDoublev"));
    if (getDoublev) getDoublev(GL_PROJECTION_MATRIX, m);
    check(getDoublev && m[0] == 0.5 && m[5] == 0.25 && m[12] == -1.0 && m[13] == -1.0,
          "gluOrtho2D's projection is read back through %s", kGL);
  }
  check(gluErrorString(GLU_INVALID_ENUM) != NULL, "gluErrorString (GLU is %s)",
        objectOf(fnAddress((AnyFn)&gluErrorString)));
  check(glGetError() == GL_NO_ERROR, "no GL error");

  OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
  OSMesaDestroyContext(ctx);
  return finish(DROPIN_LINKS_LIBGL ? "osmesa_glu_gl" : "osmesa_glu");
}
