// Pixel transfer, pixel map and zoom entry points (GL 1.5 §3.6.3, §3.6.5,
// §6.1.3). glPixelMap copies its values when compiled; glGetPixelMap is a
// query.
#include "api/dispatch.hpp"
#include "state/pixels/transfer.hpp"

using namespace softgl;

extern "C" {

GLAPI void APIENTRY glPixelTransferf(GLenum pname, GLfloat param) {
  api::listed<state::pixelTransferf>(pname, param);
}
GLAPI void APIENTRY glPixelTransferi(GLenum pname, GLint param) {
  api::listed<state::pixelTransferi>(pname, param);
}
GLAPI void APIENTRY glPixelZoom(GLfloat xfactor, GLfloat yfactor) {
  api::listed<state::pixelZoom>(xfactor, yfactor);
}
GLAPI void APIENTRY glPixelMapfv(GLenum map, GLsizei mapsize, const GLfloat* values) {
  api::listed<state::pixelMapfv>(map, mapsize, state::pixelMapValues(mapsize, values));
}
GLAPI void APIENTRY glPixelMapuiv(GLenum map, GLsizei mapsize, const GLuint* values) {
  api::listed<state::pixelMapuiv>(map, mapsize, state::pixelMapValues(mapsize, values));
}
GLAPI void APIENTRY glPixelMapusv(GLenum map, GLsizei mapsize, const GLushort* values) {
  api::listed<state::pixelMapusv>(map, mapsize, state::pixelMapValues(mapsize, values));
}
GLAPI void APIENTRY glGetPixelMapfv(GLenum map, GLfloat* values) {
  api::immediate<state::getPixelMapfv>(map, values);
}
GLAPI void APIENTRY glGetPixelMapuiv(GLenum map, GLuint* values) {
  api::immediate<state::getPixelMapuiv>(map, values);
}
GLAPI void APIENTRY glGetPixelMapusv(GLenum map, GLushort* values) {
  api::immediate<state::getPixelMapusv>(map, values);
}

}  // extern "C"
