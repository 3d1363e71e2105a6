/* glReadPixels errors: bad format or type, negative size, depth or stencil without such a buffer.
 */
#include "case.h"

int main(int argc, char** argv) {
  case_init_ext(argc, argv, 8, 8, OSMESA_RGBA, GL_UNSIGNED_BYTE, 0, 0, 0);
  GLubyte buf[64];
  glReadPixels(0, 0, 1, 1, GL_TRIANGLES, GL_UNSIGNED_BYTE, buf);
  log_error("bad format");
  glReadPixels(0, 0, 1, 1, GL_RGBA, GL_RGBA, buf);
  log_error("bad type");
  glReadPixels(0, 0, -1, 1, GL_RGBA, GL_UNSIGNED_BYTE, buf);
  log_error("negative width");
  glReadPixels(0, 0, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, buf);
  log_error("GL_DEPTH_COMPONENT without a depth buffer");
  glReadPixels(0, 0, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, buf);
  log_error("GL_STENCIL_INDEX without a stencil buffer");
  glBegin(GL_POINTS);
  glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, buf);
  glEnd();
  log_error("inside glBegin");
  return case_finish();
}
