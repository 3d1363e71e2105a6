/* Source compatibility of <GL/osmesa.h>: built once against Mesa's header
 * and once against softgl's. Both builds must compile with -Werror (so every
 * prototype assigns to the same function pointer type) and print the same
 * macro values; the test compares the two outputs. */
#include <GL/osmesa.h>
#include <stdio.h>

struct Macro {
  const char* name;
  long value;
};

static const struct Macro kMacros[] = {
    {"OSMESA_MAJOR_VERSION", OSMESA_MAJOR_VERSION},
    {"OSMESA_MINOR_VERSION", OSMESA_MINOR_VERSION},
    {"OSMESA_PATCH_VERSION", OSMESA_PATCH_VERSION},
    {"OSMESA_COLOR_INDEX", OSMESA_COLOR_INDEX},
    {"OSMESA_RGBA", OSMESA_RGBA},
    {"OSMESA_BGRA", OSMESA_BGRA},
    {"OSMESA_ARGB", OSMESA_ARGB},
    {"OSMESA_RGB", OSMESA_RGB},
    {"OSMESA_BGR", OSMESA_BGR},
    {"OSMESA_RGB_565", OSMESA_RGB_565},
    {"OSMESA_ROW_LENGTH", OSMESA_ROW_LENGTH},
    {"OSMESA_Y_UP", OSMESA_Y_UP},
    {"OSMESA_WIDTH", OSMESA_WIDTH},
    {"OSMESA_HEIGHT", OSMESA_HEIGHT},
    {"OSMESA_FORMAT", OSMESA_FORMAT},
    {"OSMESA_TYPE", OSMESA_TYPE},
    {"OSMESA_MAX_WIDTH", OSMESA_MAX_WIDTH},
    {"OSMESA_MAX_HEIGHT", OSMESA_MAX_HEIGHT},
    {"OSMESA_DEPTH_BITS", OSMESA_DEPTH_BITS},
    {"OSMESA_STENCIL_BITS", OSMESA_STENCIL_BITS},
    {"OSMESA_ACCUM_BITS", OSMESA_ACCUM_BITS},
    {"OSMESA_PROFILE", OSMESA_PROFILE},
    {"OSMESA_CORE_PROFILE", OSMESA_CORE_PROFILE},
    {"OSMESA_COMPAT_PROFILE", OSMESA_COMPAT_PROFILE},
    {"OSMESA_CONTEXT_MAJOR_VERSION", OSMESA_CONTEXT_MAJOR_VERSION},
    {"OSMESA_CONTEXT_MINOR_VERSION", OSMESA_CONTEXT_MINOR_VERSION},
};

/* The prototypes as a program uses them: any difference in a parameter or
 * return type is an incompatible-pointer error. */
static OSMesaContext (*const createContext)(GLenum, OSMesaContext) = OSMesaCreateContext;
static OSMesaContext (*const createContextExt)(GLenum, GLint, GLint, GLint,
                                               OSMesaContext) = OSMesaCreateContextExt;
static OSMesaContext (*const createContextAttribs)(const int*,
                                                   OSMesaContext) = OSMesaCreateContextAttribs;
static void (*const destroyContext)(OSMesaContext) = OSMesaDestroyContext;
static GLboolean (*const makeCurrent)(OSMesaContext, void*, GLenum, GLsizei,
                                      GLsizei) = OSMesaMakeCurrent;
static OSMesaContext (*const getCurrentContext)(void) = OSMesaGetCurrentContext;
static void (*const pixelStore)(GLint, GLint) = OSMesaPixelStore;
static void (*const getIntegerv)(GLint, GLint*) = OSMesaGetIntegerv;
static GLboolean (*const getDepthBuffer)(OSMesaContext, GLint*, GLint*, GLint*,
                                         void**) = OSMesaGetDepthBuffer;
static GLboolean (*const getColorBuffer)(OSMesaContext, GLint*, GLint*, GLint*,
                                         void**) = OSMesaGetColorBuffer;
static OSMESAproc (*const getProcAddress)(const char*) = OSMesaGetProcAddress;
static void (*const colorClamp)(GLboolean) = OSMesaColorClamp;
static void (*const postprocess)(OSMesaContext, const char*, unsigned) = OSMesaPostprocess;

int main(void) {
  const void* const used[] = {&createContext,  &createContextExt, &createContextAttribs,
                              &destroyContext, &makeCurrent,      &getCurrentContext,
                              &pixelStore,     &getIntegerv,      &getDepthBuffer,
                              &getColorBuffer, &getProcAddress,   &colorClamp,
                              &postprocess};
  for (size_t i = 0; i < sizeof kMacros / sizeof kMacros[0]; ++i)
    printf("%s=%ld\n", kMacros[i].name, kMacros[i].value);
  printf("prototypes=%u\n", (unsigned)(sizeof used / sizeof used[0]));
  printf("sizeof(OSMesaContext)=%u\n", (unsigned)sizeof(OSMesaContext));
  return 0;
}
