#pragma once
// Buffer object commands (GL 1.5 §2.9) and the lookups the array draws use.
// None of them is compiled into display lists (§5.4); all raise
// GL_INVALID_OPERATION between Begin and End.
#include "state/core/context.hpp"

namespace softgl::state {

// Largest data store glBufferData accepts; larger requests are
// GL_OUT_OF_MEMORY, so one call can never take the machine's memory.
inline constexpr GLsizeiptr kMaxBufferBytes = GLsizeiptr{1} << 30;

void genBuffers(Context& ctx, GLsizei n, GLuint* buffers);
void deleteBuffers(Context& ctx, GLsizei n, const GLuint* buffers);
GLboolean isBuffer(Context& ctx, GLuint buffer);
void bindBuffer(Context& ctx, GLenum target, GLuint buffer);
void bufferData(Context& ctx, GLenum target, GLsizeiptr size, const void* data, GLenum usage);
void bufferSubData(Context& ctx, GLenum target, GLintptr offset, GLsizeiptr size, const void* data);
void getBufferSubData(Context& ctx, GLenum target, GLintptr offset, GLsizeiptr size, void* data);
void* mapBuffer(Context& ctx, GLenum target, GLenum access);
GLboolean unmapBuffer(Context& ctx, GLenum target);
void getBufferParameteriv(Context& ctx, GLenum target, GLenum pname, GLint* params);
void getBufferPointerv(Context& ctx, GLenum target, GLenum pname, void** params);

// The object named `name`, or null (0 and deleted names have none).
const BufferObject* findBuffer(const Context& ctx, GLuint name);

}  // namespace softgl::state
