// Buffer object entry points (GL 1.5 §2.9), also under their
// ARB_vertex_buffer_object names (same tokens, same semantics). None is
// compiled into display lists (§5.4).
#define GL_GLEXT_PROTOTYPES 1
#include "api/dispatch.hpp"
#include "state/vertex/buffer_objects.hpp"

using namespace softgl;

extern "C" {

GLAPI void APIENTRY glGenBuffers(GLsizei n, GLuint* buffers) {
  api::immediate<state::genBuffers>(n, buffers);
}
GLAPI void APIENTRY glDeleteBuffers(GLsizei n, const GLuint* buffers) {
  api::immediate<state::deleteBuffers>(n, buffers);
}
GLAPI GLboolean APIENTRY glIsBuffer(GLuint buffer) {
  return api::immediate<state::isBuffer>(buffer);
}
GLAPI void APIENTRY glBindBuffer(GLenum target, GLuint buffer) {
  api::immediate<state::bindBuffer>(target, buffer);
}
GLAPI void APIENTRY glBufferData(GLenum target, GLsizeiptr size, const void* data, GLenum usage) {
  api::immediate<state::bufferData>(target, size, data, usage);
}
GLAPI void APIENTRY glBufferSubData(GLenum target, GLintptr offset, GLsizeiptr size,
                                    const void* data) {
  api::immediate<state::bufferSubData>(target, offset, size, data);
}
GLAPI void APIENTRY glGetBufferSubData(GLenum target, GLintptr offset, GLsizeiptr size,
                                       void* data) {
  api::immediate<state::getBufferSubData>(target, offset, size, data);
}
GLAPI void* APIENTRY glMapBuffer(GLenum target, GLenum access) {
  return api::immediate<state::mapBuffer>(target, access);
}
GLAPI GLboolean APIENTRY glUnmapBuffer(GLenum target) {
  return api::immediate<state::unmapBuffer>(target);
}
GLAPI void APIENTRY glGetBufferParameteriv(GLenum target, GLenum pname, GLint* params) {
  api::immediate<state::getBufferParameteriv>(target, pname, params);
}
GLAPI void APIENTRY glGetBufferPointerv(GLenum target, GLenum pname, void** params) {
  api::immediate<state::getBufferPointerv>(target, pname, params);
}

// ARB_vertex_buffer_object.
GLAPI void APIENTRY glGenBuffersARB(GLsizei n, GLuint* buffers) {
  api::immediate<state::genBuffers>(n, buffers);
}
GLAPI void APIENTRY glDeleteBuffersARB(GLsizei n, const GLuint* buffers) {
  api::immediate<state::deleteBuffers>(n, buffers);
}
GLAPI GLboolean APIENTRY glIsBufferARB(GLuint buffer) {
  return api::immediate<state::isBuffer>(buffer);
}
GLAPI void APIENTRY glBindBufferARB(GLenum target, GLuint buffer) {
  api::immediate<state::bindBuffer>(target, buffer);
}
GLAPI void APIENTRY glBufferDataARB(GLenum target, GLsizeiptrARB size, const void* data,
                                    GLenum usage) {
  api::immediate<state::bufferData>(target, size, data, usage);
}
GLAPI void APIENTRY glBufferSubDataARB(GLenum target, GLintptrARB offset, GLsizeiptrARB size,
                                       const void* data) {
  api::immediate<state::bufferSubData>(target, offset, size, data);
}
GLAPI void APIENTRY glGetBufferSubDataARB(GLenum target, GLintptrARB offset, GLsizeiptrARB size,
                                          void* data) {
  api::immediate<state::getBufferSubData>(target, offset, size, data);
}
GLAPI void* APIENTRY glMapBufferARB(GLenum target, GLenum access) {
  return api::immediate<state::mapBuffer>(target, access);
}
GLAPI GLboolean APIENTRY glUnmapBufferARB(GLenum target) {
  return api::immediate<state::unmapBuffer>(target);
}
GLAPI void APIENTRY glGetBufferParameterivARB(GLenum target, GLenum pname, GLint* params) {
  api::immediate<state::getBufferParameteriv>(target, pname, params);
}
GLAPI void APIENTRY glGetBufferPointervARB(GLenum target, GLenum pname, void** params) {
  api::immediate<state::getBufferPointerv>(target, pname, params);
}

}  // extern "C"
