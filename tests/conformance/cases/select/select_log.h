/* Logs selection hit records one a line (shared by the selection cases): name count, min and
 * max depth, the names. */
#ifndef SOFTGL_CONFORMANCE_SELECT_LOG_H
#define SOFTGL_CONFORMANCE_SELECT_LOG_H

#include <stdio.h>

#include "case.h"

static void log_records(const char* what, GLint hits, const GLuint* buf, int size) {
  char line[512];
  log_int(what, hits);
  int at = 0;
  for (GLint h = 0; h < hits && at + 3 <= size; ++h) {
    const GLuint count = buf[at];
    int n = snprintf(line, sizeof line, "count %u min %u max %u names", count, buf[at + 1],
                     buf[at + 2]);
    for (GLuint i = 0; i < count && at + 3 + (int)i < size && n < 400; ++i)
      n += snprintf(line + n, sizeof line - (size_t)n, " %u", buf[at + 3 + (int)i]);
    log_str("hit", line);
    at += 3 + (int)count;
  }
}

#endif
