/* Errors of glDrawPixels, glCopyPixels, glPixelZoom, glPixelTransfer and glBitmap: negative sizes,
 * bad formats and types, GL_BITMAP with colour formats, mismatched packed types, depth and stencil
 * without such buffers, calls inside glBegin/glEnd; an invalid raster position is no error. */
#define GL_GLEXT_PROTOTYPES
#include "case.h"

#include <GL/glext.h>

int main(int argc, char** argv) {
  case_init_ext(argc, argv, 8, 8, OSMESA_RGBA, GL_UNSIGNED_BYTE, 0, 0, 0);
  GLubyte buf[256] = {0};
  glDrawPixels(-1, 1, GL_RGBA, GL_UNSIGNED_BYTE, buf);
  log_error("glDrawPixels negative width");
  glDrawPixels(1, -1, GL_RGBA, GL_UNSIGNED_BYTE, buf);
  log_error("glDrawPixels negative height");
  glDrawPixels(1, 1, GL_TRIANGLES, GL_UNSIGNED_BYTE, buf);
  log_error("glDrawPixels bad format");
  glDrawPixels(1, 1, GL_RGBA, GL_RGBA, buf);
  log_error("glDrawPixels bad type");
  glDrawPixels(1, 1, GL_RGB, GL_BITMAP, buf);
  log_error("glDrawPixels GL_RGB with GL_BITMAP");
  glDrawPixels(1, 1, GL_BGRA, GL_UNSIGNED_BYTE_3_3_2, buf);
  log_error("glDrawPixels GL_BGRA with 3_3_2");
  glDrawPixels(1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT_5_6_5, buf);
  log_error("glDrawPixels depth with 5_6_5");
  glDrawPixels(1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, buf);
  log_error("glDrawPixels depth without a depth buffer");
  glDrawPixels(1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, buf);
  log_error("glDrawPixels stencil without a stencil buffer");
  glDrawPixels(1, 1, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, buf);
  log_error("glDrawPixels GL_COLOR_INDEX in RGBA");
  glCopyPixels(0, 0, -1, 1, GL_COLOR);
  log_error("glCopyPixels negative width");
  glCopyPixels(0, 0, 1, 1, GL_RGBA);
  log_error("glCopyPixels bad type");
  glCopyPixels(0, 0, 1, 1, GL_DEPTH);
  log_error("glCopyPixels depth without a depth buffer");
  glCopyPixels(0, 0, 1, 1, GL_STENCIL);
  log_error("glCopyPixels stencil without a stencil buffer");
  glBitmap(-1, 1, 0, 0, 0, 0, buf);
  log_error("glBitmap negative width");
  glRasterPos2f(5, 5); /* outside the default view volume */
  GLint valid;
  glGetIntegerv(GL_CURRENT_RASTER_POSITION_VALID, &valid);
  log_int("valid", valid);
  glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, buf);
  log_error("glDrawPixels with an invalid raster position");
  glCopyPixels(0, 0, 1, 1, GL_COLOR);
  log_error("glCopyPixels with an invalid raster position");
  glDrawPixels(1, 1, GL_RGBA, GL_RGBA, buf);
  log_error("bad type with an invalid raster position");
  glBegin(GL_POINTS);
  glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, buf);
  glEnd();
  log_error("glDrawPixels inside glBegin");
  glBegin(GL_POINTS);
  glCopyPixels(0, 0, 1, 1, GL_COLOR);
  glEnd();
  log_error("glCopyPixels inside glBegin");
  glBegin(GL_POINTS);
  glPixelZoom(2, 2);
  glEnd();
  log_error("glPixelZoom inside glBegin");
  glBegin(GL_POINTS);
  glBitmap(0, 0, 0, 0, 1, 1, NULL);
  glEnd();
  log_error("glBitmap inside glBegin");
  glBegin(GL_POINTS);
  glWindowPos2i(0, 0);
  glEnd();
  log_error("glWindowPos inside glBegin");
  return case_finish();
}
