/* A context created with a share list sees the display lists of the first. */
#include "case.h"

int main(int argc, char** argv) {
  OSMesaContext a = case_init(argc, argv, 32, 32);
  GLuint l = glGenLists(1);
  glNewList(l, GL_COMPILE);
  glColor3f(0, 1, 0.5f);
  glRectf(-0.5f, -0.5f, 0.5f, 0.5f);
  glEndList();
  static GLubyte other[32 * 32 * 4];
  OSMesaContext b = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, a);
  OSMesaMakeCurrent(b, other, GL_UNSIGNED_BYTE, 32, 32);
  log_int("glIsList in the sharing context", glIsList(l));
  glClear(GL_COLOR_BUFFER_BIT);
  glCallList(l);
  glFinish();
  OSMesaMakeCurrent(a, case_buffer(), GL_UNSIGNED_BYTE, 32, 32);
  OSMesaDestroyContext(b);
  case_set_image(other, 32, 32, OSMESA_RGBA, GL_UNSIGNED_BYTE, 0, 1);
  return case_finish();
}
