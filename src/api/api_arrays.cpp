// Vertex array entry points (GL 1.5 §2.8). Client state is never compiled;
// the draws are compiled with their array contents read at compile time.
#include "api/dispatch.hpp"
#include "state/vertex/arrays.hpp"

using namespace softgl;

namespace {

// Runs Draw now, or records it with Record while a list is compiled (and
// runs it too under GL_COMPILE_AND_EXECUTE).
template <auto Draw, auto Record, typename... Args>
void drawOrRecord(Args... args) {
  state::Context* ctx = state::currentContext();
  if (!ctx) return;
  if (ctx->lists.compiling) {
    Record(*ctx, args...);
    if (ctx->lists.compileMode != GL_COMPILE_AND_EXECUTE) return;
  }
  Draw(*ctx, args...);
}

}  // namespace

extern "C" {

GLAPI void APIENTRY glVertexPointer(GLint size, GLenum type, GLsizei stride, const void* ptr) {
  api::immediate<state::vertexPointer>(size, type, stride, ptr);
}
GLAPI void APIENTRY glNormalPointer(GLenum type, GLsizei stride, const void* ptr) {
  api::immediate<state::normalPointer>(type, stride, ptr);
}
GLAPI void APIENTRY glColorPointer(GLint size, GLenum type, GLsizei stride, const void* ptr) {
  api::immediate<state::colorPointer>(size, type, stride, ptr);
}
GLAPI void APIENTRY glSecondaryColorPointer(GLint size, GLenum type, GLsizei stride,
                                            const void* ptr) {
  api::immediate<state::secondaryColorPointer>(size, type, stride, ptr);
}
GLAPI void APIENTRY glFogCoordPointer(GLenum type, GLsizei stride, const void* ptr) {
  api::immediate<state::fogCoordPointer>(type, stride, ptr);
}
GLAPI void APIENTRY glTexCoordPointer(GLint size, GLenum type, GLsizei stride, const void* ptr) {
  api::immediate<state::texCoordPointer>(size, type, stride, ptr);
}
GLAPI void APIENTRY glEdgeFlagPointer(GLsizei stride, const void* ptr) {
  api::immediate<state::edgeFlagPointer>(stride, ptr);
}
GLAPI void APIENTRY glIndexPointer(GLenum type, GLsizei stride, const void* ptr) {
  api::immediate<state::indexPointer>(type, stride, ptr);
}
GLAPI void APIENTRY glEnableClientState(GLenum array) {
  api::immediate<state::enableClientState>(array);
}
GLAPI void APIENTRY glDisableClientState(GLenum array) {
  api::immediate<state::disableClientState>(array);
}
GLAPI void APIENTRY glClientActiveTexture(GLenum texture) {
  api::immediate<state::clientActiveTexture>(texture);
}
GLAPI void APIENTRY glInterleavedArrays(GLenum format, GLsizei stride, const void* ptr) {
  api::immediate<state::interleavedArrays>(format, stride, ptr);
}
GLAPI void APIENTRY glGetPointerv(GLenum pname, void** params) {
  api::immediate<state::getPointerv>(pname, params);
}

GLAPI void APIENTRY glArrayElement(GLint i) {
  drawOrRecord<state::arrayElement, state::recordArrayElement>(i);
}
GLAPI void APIENTRY glDrawArrays(GLenum mode, GLint first, GLsizei count) {
  drawOrRecord<state::drawArrays, state::recordDrawArrays>(mode, first, count);
}
GLAPI void APIENTRY glDrawElements(GLenum mode, GLsizei count, GLenum type, const void* indices) {
  drawOrRecord<state::drawElements, state::recordDrawElements>(mode, count, type, indices);
}
GLAPI void APIENTRY glDrawRangeElements(GLenum mode, GLuint start, GLuint end, GLsizei count,
                                        GLenum type, const void* indices) {
  drawOrRecord<state::drawRangeElements, state::recordDrawRangeElements>(mode, start, end, count,
                                                                         type, indices);
}

}  // extern "C"

// GL 1.4 multi-draws and the EXT names of the GL 1.2/1.4 draws
// (EXT_draw_range_elements, EXT_multi_draw_arrays).
extern "C" {

GLAPI void APIENTRY glMultiDrawArrays(GLenum mode, const GLint* first, const GLsizei* count,
                                      GLsizei primcount) {
  drawOrRecord<state::multiDrawArrays, state::recordMultiDrawArrays>(mode, first, count, primcount);
}
GLAPI void APIENTRY glMultiDrawElements(GLenum mode, const GLsizei* count, GLenum type,
                                        const void* const* indices, GLsizei primcount) {
  drawOrRecord<state::multiDrawElements, state::recordMultiDrawElements>(mode, count, type, indices,
                                                                         primcount);
}
GLAPI void APIENTRY glMultiDrawArraysEXT(GLenum mode, const GLint* first, const GLsizei* count,
                                         GLsizei primcount) {
  drawOrRecord<state::multiDrawArrays, state::recordMultiDrawArrays>(mode, first, count, primcount);
}
GLAPI void APIENTRY glMultiDrawElementsEXT(GLenum mode, const GLsizei* count, GLenum type,
                                           const void* const* indices, GLsizei primcount) {
  drawOrRecord<state::multiDrawElements, state::recordMultiDrawElements>(mode, count, type, indices,
                                                                         primcount);
}
GLAPI void APIENTRY glDrawRangeElementsEXT(GLenum mode, GLuint start, GLuint end, GLsizei count,
                                           GLenum type, const void* indices) {
  drawOrRecord<state::drawRangeElements, state::recordDrawRangeElements>(mode, start, end, count,
                                                                         type, indices);
}

}  // extern "C"
