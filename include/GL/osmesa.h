/* softgl: the OSMesa off-screen context API.
 *
 * A program renders with OpenGL into memory it owns: create a context, bind
 * it to a buffer with OSMesaMakeCurrent, draw, call glFinish, read the
 * buffer. Names, values and prototypes are those of Mesa's <GL/osmesa.h>, so
 * programs written for Mesa's libOSMesa build and link against softgl
 * unchanged.
 *
 * softgl implements the GL 1.x compatibility profile only; a request for a
 * core profile or a newer version makes OSMesaCreateContextAttribs fail.
 */
#ifndef OSMESA_H
#define OSMESA_H

#include <GL/gl.h>

#ifdef __cplusplus
extern "C" {
#endif

/* The version of the OSMesa interface (the one Mesa's header declares). */
#define OSMESA_MAJOR_VERSION 11
#define OSMESA_MINOR_VERSION 2
#define OSMESA_PATCH_VERSION 0

/* Pixel formats: the `format` of OSMesaCreateContext and OSMESA_FORMAT.
 * OSMESA_COLOR_INDEX is declared for source compatibility; softgl has no
 * colour-index rendering, so contexts of that format are not created. */
#define OSMESA_COLOR_INDEX GL_COLOR_INDEX
#define OSMESA_RGBA GL_RGBA
#define OSMESA_BGRA 0x1
#define OSMESA_ARGB 0x2
#define OSMESA_RGB GL_RGB
#define OSMESA_BGR 0x4
#define OSMESA_RGB_565 0x5

/* OSMesaPixelStore parameters. */
#define OSMESA_ROW_LENGTH 0x10 /* pixels between row starts; 0 = the width */
#define OSMESA_Y_UP 0x11       /* nonzero: the first row in memory is the bottom */

/* OSMesaGetIntegerv parameters. */
#define OSMESA_WIDTH 0x20
#define OSMESA_HEIGHT 0x21
#define OSMESA_FORMAT 0x22
#define OSMESA_TYPE 0x23
#define OSMESA_MAX_WIDTH 0x24
#define OSMESA_MAX_HEIGHT 0x25

/* OSMesaCreateContextAttribs attributes (OSMESA_FORMAT is one too). */
#define OSMESA_DEPTH_BITS 0x30
#define OSMESA_STENCIL_BITS 0x31
#define OSMESA_ACCUM_BITS 0x32
#define OSMESA_PROFILE 0x33
#define OSMESA_CORE_PROFILE 0x34
#define OSMESA_COMPAT_PROFILE 0x35
#define OSMESA_CONTEXT_MAJOR_VERSION 0x36
#define OSMESA_CONTEXT_MINOR_VERSION 0x37

/* An off-screen rendering context. */
typedef struct osmesa_context *OSMesaContext;

/* A function returned by OSMesaGetProcAddress; cast it to its real type. */
typedef void (*OSMESAproc)();

/* A context with a 24-bit depth, 8-bit stencil and no accumulation buffer.
 * Display lists are shared with `sharelist` if it is not NULL. */
GLAPI OSMesaContext GLAPIENTRY OSMesaCreateContext(GLenum format, OSMesaContext sharelist);

/* As OSMesaCreateContext, with the ancillary buffer sizes given in bits
 * (0 for none). NULL if the format is not supported or a size is negative. */
GLAPI OSMesaContext GLAPIENTRY OSMesaCreateContextExt(GLenum format, GLint depthBits,
                                                      GLint stencilBits, GLint accumBits,
                                                      OSMesaContext sharelist);

/* A context described by (attribute, value) pairs ending with 0. Unlisted
 * attributes default to OSMESA_RGBA, no depth, stencil or accumulation
 * buffer, the compatibility profile, version 1.0. */
GLAPI OSMesaContext GLAPIENTRY OSMesaCreateContextAttribs(const int *attribList,
                                                          OSMesaContext sharelist);

GLAPI void GLAPIENTRY OSMesaDestroyContext(OSMesaContext ctx);

/* Binds `ctx` to the calling thread and makes `buffer` (width x height
 * pixels of `type`: GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT_5_6_5 for
 * OSMESA_RGB_565, GL_FLOAT) its colour buffer. OSMesaMakeCurrent(NULL, NULL,
 * 0, 0, 0) releases the thread's context. GL_FALSE on bad arguments. */
GLAPI GLboolean GLAPIENTRY OSMesaMakeCurrent(OSMesaContext ctx, void *buffer, GLenum type,
                                             GLsizei width, GLsizei height);

GLAPI OSMesaContext GLAPIENTRY OSMesaGetCurrentContext(void);

/* Sets OSMESA_ROW_LENGTH or OSMESA_Y_UP of the current context. */
GLAPI void GLAPIENTRY OSMesaPixelStore(GLint pname, GLint value);

/* Queries OSMESA_WIDTH ... OSMESA_MAX_HEIGHT, OSMESA_ROW_LENGTH, OSMESA_Y_UP
 * of the current context. */
GLAPI void GLAPIENTRY OSMesaGetIntegerv(GLint pname, GLint *value);

/* The depth buffer of `c`: its size, the bytes per stored value and its
 * memory. GL_FALSE (and zeros) if it has none. */
GLAPI GLboolean GLAPIENTRY OSMesaGetDepthBuffer(OSMesaContext c, GLint *width, GLint *height,
                                                GLint *bytesPerValue, void **buffer);

/* The colour buffer `c` is bound to: its size, OSMESA format and memory. */
GLAPI GLboolean GLAPIENTRY OSMesaGetColorBuffer(OSMesaContext c, GLint *width, GLint *height,
                                                GLint *format, void **buffer);

/* The address of the exported gl* or OSMesa* function `funcName`, or NULL. */
GLAPI OSMESAproc GLAPIENTRY OSMesaGetProcAddress(const char *funcName);

/* Whether colours written to a GL_FLOAT buffer are clamped to [0, 1]
 * (default GL_TRUE). */
GLAPI void GLAPIENTRY OSMesaColorClamp(GLboolean enable);

/* Mesa's post-processing filters. softgl has none: disabling a filter
 * succeeds trivially, enabling one is refused with a message on stderr. */
GLAPI void GLAPIENTRY OSMesaPostprocess(OSMesaContext osmesa, const char *filter,
                                        unsigned enable_value);

#ifdef __cplusplus
}
#endif

#endif /* OSMESA_H */
