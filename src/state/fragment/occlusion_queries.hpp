#pragma once
// Occlusion queries (GL 1.5 §4.1.6, §6.1.12). GL_SAMPLES_PASSED counts the
// fragments that pass every per-fragment test between glBeginQuery and
// glEndQuery: the rasterizer's fragmentsWritten() counts exactly those (also
// with all colour channels masked). Drawing is synchronous, so a result is
// available as soon as glEndQuery returns.
#include "state/core/context.hpp"

namespace softgl::state {

void genQueries(Context& ctx, GLsizei n, GLuint* ids);
void deleteQueries(Context& ctx, GLsizei n, const GLuint* ids);
GLboolean isQuery(Context& ctx, GLuint id);
void beginQuery(Context& ctx, GLenum target, GLuint id);  // compiled into lists
void endQuery(Context& ctx, GLenum target);               // compiled into lists
void getQueryiv(Context& ctx, GLenum target, GLenum pname, GLint* params);
void getQueryObjectiv(Context& ctx, GLuint id, GLenum pname, GLint* params);
void getQueryObjectuiv(Context& ctx, GLuint id, GLenum pname, GLuint* params);

// GL_QUERY_COUNTER_BITS: the counter is 64 bits wide.
inline constexpr int kQueryCounterBits = 64;

}  // namespace softgl::state
