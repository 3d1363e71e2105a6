// Pixel-store and pixel-readback entry points (GL 1.5 §3.6.1, §4.3.2); both
// execute immediately, never compiled.
#include "api/dispatch.hpp"
#include "state/pixels/store.hpp"
#include "state/pixels/read.hpp"

using namespace softgl;

extern "C" {

GLAPI void APIENTRY glPixelStorei(GLenum pname, GLint param) {
  api::immediate<state::pixelStorei>(pname, param);
}
GLAPI void APIENTRY glPixelStoref(GLenum pname, GLfloat param) {
  api::immediate<state::pixelStoref>(pname, param);
}
GLAPI void APIENTRY glReadPixels(GLint x, GLint y, GLsizei width, GLsizei height, GLenum format,
                                 GLenum type, void* pixels) {
  api::immediate<state::readPixels>(x, y, width, height, format, type, pixels);
}

}  // extern "C"
