/* Buffer objects are shared with the share context (GL 1.5 appendix D): a buffer filled in one
 * context is drawn from in the other. */
#define GL_GLEXT_PROTOTYPES
#include <stdlib.h>

#include "case.h"

int main(int argc, char** argv) {
  OSMesaContext first = case_init(argc, argv, 64, 64);
  static const GLfloat v[] = {4, 4, 60, 4, 32, 60};
  GLuint buf;
  glGenBuffers(1, &buf);
  glBindBuffer(GL_ARRAY_BUFFER, buf);
  glBufferData(GL_ARRAY_BUFFER, sizeof v, v, GL_STATIC_DRAW);
  OSMesaContext second = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, first);
  GLubyte* pixels = calloc(64 * 64, 4);
  OSMesaMakeCurrent(second, pixels, GL_UNSIGNED_BYTE, 64, 64);
  log_int("glIsBuffer(buf) in the second context", glIsBuffer(buf));
  GLint b;
  glGetIntegerv(GL_ARRAY_BUFFER_BINDING, &b);
  log_int("GL_ARRAY_BUFFER_BINDING in the second context", b);
  glBindBuffer(GL_ARRAY_BUFFER, buf);
  glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_SIZE, &b);
  log_int("GL_BUFFER_SIZE seen from the second context", b);
  case_pixel_projection();
  glClearColor(0.1f, 0.1f, 0.1f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glVertexPointer(2, GL_FLOAT, 0, 0);
  glEnableClientState(GL_VERTEX_ARRAY);
  glColor3f(1, 0, 1);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  log_error("draw in the second context");
  glFinish();
  case_set_image(pixels, 64, 64, OSMESA_RGBA, GL_UNSIGNED_BYTE, 64, 1);
  OSMesaMakeCurrent(first, case_buffer(), GL_UNSIGNED_BYTE, 64, 64);
  int status = case_finish();
  OSMesaDestroyContext(second);
  free(pixels);
  return status;
}
