/* Shared helper of the conformance cases: one OSMesa context, one image, one log.
 *
 * A case is an ordinary legacy GL program:
 *
 *     int main(int argc, char **argv) {
 *         case_init(argc, argv, 64, 64);
 *         ... draw, log_int(...), log_error("after glFoo") ...
 *         return case_finish();
 *     }
 *
 * It is run as `case OUTDIR` and writes OUTDIR/image.pam (RGBA, top row first) and
 * OUTDIR/log.txt. Log lines starting with '#' are metadata (renderer, library path, timing)
 * that the runner reads but does not compare. */
#ifndef SOFTGL_CONFORMANCE_CASE_H
#define SOFTGL_CONFORMANCE_CASE_H

#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Creates a context (RGBA, GL_UNSIGNED_BYTE, 24 depth bits, no stencil/accum) on a w x h
 * buffer, makes it current, disables dithering and logs the context's bits. */
OSMesaContext case_init(int argc, char** argv, int w, int h);
/* Same with explicit OSMesaCreateContextExt arguments and buffer type. Returns NULL (and logs
 * why) when the implementation refuses the combination; case_finish then writes a blank image. */
OSMesaContext case_init_ext(int argc, char** argv, int w, int h, GLenum format, GLenum type,
                            GLint depth_bits, GLint stencil_bits, GLint accum_bits);
/* The colour buffer given to OSMesaMakeCurrent by case_init*. */
void* case_buffer(void);
int case_width(void);
int case_height(void);

/* Makes `buf` (w x h of OSMesa `format`/`type`, `row_length` pixels a row, bottom row first
 * when y_up) the image that case_finish writes, converted to RGBA8. */
void case_set_image(const void* buf, int w, int h, GLenum format, GLenum type, int row_length,
                    int y_up);
/* glFinish, logs the final glGetError, writes image and log, destroys the context. */
int case_finish(void);

/* Log lines: "name: value". Floats use %.6g, the precision the runner compares at. */
void log_int(const char* name, GLint v);
void log_ints(const char* name, int n, const GLint* v);
void log_float(const char* name, GLfloat v);
void log_floats(const char* name, int n, const GLfloat* v);
void log_doubles(const char* name, int n, const GLdouble* v);
void log_bytes(const char* name, int n, const GLubyte* v);
void log_str(const char* name, const char* s);
/* Logs "error <what>: GL_..." with glGetError's name; returns the error. */
GLenum log_error(const char* what);
const char* case_error_name(GLenum e);
/* Logs every glGetError until GL_NO_ERROR (there is at most one per error kind). */
void log_all_errors(const char* what);

/* Geometry without GLU: a unit sphere with normals, and a (-1..1)^2 square at z = 0 with
 * normal +z tessellated into n x n quads (per-vertex lighting needs the vertices). */
void case_sphere(int slices, int stacks);
void case_grid(int n);
/* glOrtho(0, w, 0, h, -1, 1) with identity modelview: one unit is one pixel. */
void case_pixel_projection(void);
/* glOrtho(-1.2, 1.2, -1.2, 1.2, -2, 2): a unit sphere or grid fills the view, +z faces the
 * viewer (window depth 0.5 - z / 4). */
void case_unit_projection(void);
/* A fixed picture for buffer-format cases: quads of primary colours and a smooth triangle, in
 * pixel coordinates of the current buffer, over a dark grey clear. (No lines: the Mesa drivers
 * rasterize lines differently, which would blur what these cases are about.) */
void case_test_pattern(void);
/* The lighting cases' stage: unit projection, colour and depth cleared, depth test on,
 * lighting and GL_LIGHT0 on, and every contribution switched off (global ambient, light 0's
 * diffuse and specular black; material defaults), so a case adds just the term it tests. */
void case_lighting_stage(void);
/* Clears, sets the pixel projection and calls draw() twice: GL_FLAT in the left half, then
 * GL_SMOOTH translated by half the width into the right half. */
void case_flat_and_smooth(void (*draw)(void));

#ifdef __cplusplus
}
#endif

#endif
