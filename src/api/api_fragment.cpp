// Per-fragment and framebuffer entry points (GL 1.5 §4.1-4.2).
#include "api/dispatch.hpp"
#include "state/fragment/framebuffer_control.hpp"

using namespace softgl;

extern "C" {

GLAPI void GLAPIENTRY glScissor(GLint x, GLint y, GLsizei width, GLsizei height) {
  api::listed<state::scissor>(x, y, width, height);
}
GLAPI void GLAPIENTRY glDepthFunc(GLenum func) {
  api::listed<state::depthFunc>(func);
}
GLAPI void GLAPIENTRY glDepthMask(GLboolean flag) {
  api::listed<state::depthMask>(flag != GL_FALSE);
}
GLAPI void GLAPIENTRY glColorMask(GLboolean r, GLboolean g, GLboolean b, GLboolean a) {
  api::listed<state::colorMask>(r != GL_FALSE, g != GL_FALSE, b != GL_FALSE, a != GL_FALSE);
}
GLAPI void GLAPIENTRY glStencilMask(GLuint mask) {
  api::listed<state::stencilMask>(mask);
}
GLAPI void GLAPIENTRY glIndexMask(GLuint mask) {
  api::listed<state::indexMask>(mask);
}

GLAPI void GLAPIENTRY glClearColor(GLfloat r, GLfloat g, GLfloat b, GLfloat a) {
  api::listed<state::clearColor>(r, g, b, a);
}
GLAPI void GLAPIENTRY glClearDepth(GLdouble depth) {
  api::listed<state::clearDepth>(depth);
}
GLAPI void GLAPIENTRY glClearStencil(GLint s) {
  api::listed<state::clearStencil>(s);
}
GLAPI void GLAPIENTRY glClearIndex(GLfloat c) {
  api::listed<state::clearIndex>(c);
}
GLAPI void GLAPIENTRY glClearAccum(GLfloat r, GLfloat g, GLfloat b, GLfloat a) {
  api::listed<state::clearAccum>(r, g, b, a);
}
GLAPI void GLAPIENTRY glClear(GLbitfield mask) {
  api::listed<state::clear>(mask);
}

GLAPI void GLAPIENTRY glDrawBuffer(GLenum mode) {
  api::listed<state::drawBuffer>(mode);
}
GLAPI void GLAPIENTRY glReadBuffer(GLenum mode) {
  api::listed<state::readBuffer>(mode);
}

}  // extern "C"
