// glMultiDrawArrays and glMultiDrawElements (GL 1.4 §2.8): the same as
// primcount glDrawArrays / glDrawElements calls, except that the whole call
// is checked first (as Mesa does) so that a bad count draws nothing.
#include "state/core/gl_checks.hpp"
#include "state/vertex/arrays.hpp"

namespace softgl::state {

namespace {

// The whole call's error, or GL_NO_ERROR: primcount, mode, then each count.
GLenum multiDrawError(GLenum mode, const GLsizei* count, GLsizei primcount) {
  if (primcount < 0) return GL_INVALID_VALUE;
  if (mode > GL_POLYGON) return GL_INVALID_ENUM;  // GL_POINTS == 0
  if (!count) return GL_NO_ERROR;
  for (GLsizei i = 0; i < primcount; ++i)
    if (count[i] < 0) return GL_INVALID_VALUE;
  return GL_NO_ERROR;
}

// A compiled command that raises `e` when the list executes.
void recordError(Context& ctx, GLenum e) {
  ctx.lists.pending.commands.emplace_back([e](Context& c) {
    if (rejectInsideBeginEnd(c)) return;
    c.setError(e);
  });
}

}  // namespace

void multiDrawArrays(Context& ctx, GLenum mode, const GLint* first, const GLsizei* count,
                     GLsizei primcount) {
  if (rejectInsideBeginEnd(ctx)) return;
  const GLenum e = multiDrawError(mode, count, primcount);
  if (e != GL_NO_ERROR) return ctx.setError(e);
  if (!first || !count) return;
  for (GLsizei i = 0; i < primcount; ++i) drawArrays(ctx, mode, first[i], count[i]);
}

void multiDrawElements(Context& ctx, GLenum mode, const GLsizei* count, GLenum type,
                       const void* const* indices, GLsizei primcount) {
  if (rejectInsideBeginEnd(ctx)) return;
  const GLenum e = multiDrawError(mode, count, primcount);
  if (e != GL_NO_ERROR) return ctx.setError(e);
  if (!count || !indices) return;
  for (GLsizei i = 0; i < primcount; ++i) drawElements(ctx, mode, count[i], type, indices[i]);
}

void recordMultiDrawArrays(Context& ctx, GLenum mode, const GLint* first, const GLsizei* count,
                           GLsizei primcount) {
  const GLenum e = multiDrawError(mode, count, primcount);
  if (e != GL_NO_ERROR) return recordError(ctx, e);
  if (!first || !count) return;
  for (GLsizei i = 0; i < primcount; ++i) recordDrawArrays(ctx, mode, first[i], count[i]);
}

void recordMultiDrawElements(Context& ctx, GLenum mode, const GLsizei* count, GLenum type,
                             const void* const* indices, GLsizei primcount) {
  const GLenum e = multiDrawError(mode, count, primcount);
  if (e != GL_NO_ERROR) return recordError(ctx, e);
  if (!count || !indices) return;
  for (GLsizei i = 0; i < primcount; ++i) recordDrawElements(ctx, mode, count[i], type, indices[i]);
}

}  // namespace softgl::state
