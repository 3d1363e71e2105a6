/* OSMesaCreateContextAttribs with format, depth and stencil attributes, made current on a buffer.
 */
#include "case.h"

int main(int argc, char** argv) {
  OSMesaContext first = case_init(argc, argv, 32, 32);
  static const int attribs[] = {OSMESA_FORMAT,
                                OSMESA_BGRA,
                                OSMESA_DEPTH_BITS,
                                16,
                                OSMESA_STENCIL_BITS,
                                0,
                                OSMESA_PROFILE,
                                OSMESA_COMPAT_PROFILE,
                                0};
  OSMesaContext c = OSMesaCreateContextAttribs(attribs, NULL);
  log_int("context created", c != NULL);
  static GLubyte buf[32 * 32 * 4];
  if (c && OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, 32, 32)) {
    GLint v;
    glGetIntegerv(GL_DEPTH_BITS, &v);
    log_int("GL_DEPTH_BITS", v);
    case_test_pattern();
    glFinish();
    log_bytes("bottom-left pixel (B, G, R, A)", 4, buf);
    OSMesaMakeCurrent(first, case_buffer(), GL_UNSIGNED_BYTE, 32, 32);
    OSMesaDestroyContext(c);
  }
  case_set_image(buf, 32, 32, OSMESA_BGRA, GL_UNSIGNED_BYTE, 0, 1);
  return case_finish();
}
