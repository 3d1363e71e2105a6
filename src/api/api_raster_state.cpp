// Rasterization state entry points (GL 1.5 §3.3-3.5).
#include "api/dispatch.hpp"
#include "state/rasterization/points_lines_polygons.hpp"

using namespace softgl;

extern "C" {

GLAPI void GLAPIENTRY glPointSize(GLfloat size) {
  api::listed<state::pointSize>(size);
}
GLAPI void GLAPIENTRY glLineWidth(GLfloat width) {
  api::listed<state::lineWidth>(width);
}
GLAPI void GLAPIENTRY glLineStipple(GLint factor, GLushort pattern) {
  api::listed<state::lineStipple>(factor, pattern);
}
GLAPI void GLAPIENTRY glPolygonMode(GLenum face, GLenum mode) {
  api::listed<state::polygonMode>(face, mode);
}
GLAPI void GLAPIENTRY glPolygonOffset(GLfloat factor, GLfloat units) {
  api::listed<state::polygonOffset>(factor, units);
}
// The bitmap is unpacked now, with the unpack state in effect at the call
// (or at compile time inside glNewList).
GLAPI void GLAPIENTRY glPolygonStipple(const GLubyte* mask) {
  api::listed<state::polygonStipple>(api::immediate<state::unpackPolygonStipple>(mask));
}
GLAPI void GLAPIENTRY glCullFace(GLenum mode) {
  api::listed<state::cullFace>(mode);
}
GLAPI void GLAPIENTRY glFrontFace(GLenum mode) {
  api::listed<state::frontFace>(mode);
}

}  // extern "C"
