/* Logs a feedback buffer one token per line (shared by the feedback cases). `vsize` is the
 * number of values of a vertex in the buffer's type. */
#ifndef SOFTGL_CONFORMANCE_FEEDBACK_LOG_H
#define SOFTGL_CONFORMANCE_FEEDBACK_LOG_H

#include "case.h"

static void log_feedback(GLint n, const GLfloat* buf, int vsize) {
  for (int i = 0; i < n;) {
    const int token = (int)buf[i];
    const char* name = "unknown";
    int len = 1;
    switch (token) {
      case GL_POLYGON_TOKEN:
        name = "GL_POLYGON_TOKEN";
        len = i + 1 < n ? 2 + vsize * (int)buf[i + 1] : 1;
        break;
      case GL_POINT_TOKEN:
        name = "GL_POINT_TOKEN";
        len = 1 + vsize;
        break;
      case GL_LINE_TOKEN:
        name = "GL_LINE_TOKEN";
        len = 1 + 2 * vsize;
        break;
      case GL_LINE_RESET_TOKEN:
        name = "GL_LINE_RESET_TOKEN";
        len = 1 + 2 * vsize;
        break;
      case GL_BITMAP_TOKEN:
        name = "GL_BITMAP_TOKEN";
        len = 1 + vsize;
        break;
      case GL_DRAW_PIXEL_TOKEN:
        name = "GL_DRAW_PIXEL_TOKEN";
        len = 1 + vsize;
        break;
      case GL_COPY_PIXEL_TOKEN:
        name = "GL_COPY_PIXEL_TOKEN";
        len = 1 + vsize;
        break;
      case GL_PASS_THROUGH_TOKEN:
        name = "GL_PASS_THROUGH_TOKEN";
        len = 2;
        break;
      default:
        break;
    }
    if (i + len > n) len = n - i;
    log_floats(name, len, buf + i);
    if (token == 0 || len <= 0) return;
    i += len;
  }
}

#endif
