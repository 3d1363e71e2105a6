// Occlusion query objects (GL 1.5 §4.1.6): names, the active query, results.
#include "state/fragment/occlusion_queries.hpp"

#include <algorithm>
#include <limits>
#include <optional>

#include "state/core/gl_checks.hpp"

namespace softgl::state {

namespace {

// As for buffer names: a huge glGenQueries count is GL_OUT_OF_MEMORY.
constexpr size_t kMaxQueryNames = size_t{1} << 24;

// The finished query's count, or null after raising the error: id 0, no
// query object, or the active query (§6.1.12).
const QueryObject* finishedQuery(Context& ctx, GLuint id) {
  if (rejectInsideBeginEnd(ctx)) return nullptr;
  const auto it = ctx.buffers.queries.find(id);
  if (id == 0 || it == ctx.buffers.queries.end() || id == ctx.buffers.activeQuery) {
    ctx.setError(GL_INVALID_OPERATION);
    return nullptr;
  }
  return &it->second;
}

// GL_QUERY_RESULT or GL_QUERY_RESULT_AVAILABLE, or nullopt after raising
// GL_INVALID_ENUM.
std::optional<uint64_t> queryObjectValue(Context& ctx, const QueryObject& q, GLenum pname) {
  switch (pname) {
    case GL_QUERY_RESULT:
      return q.samples;
    case GL_QUERY_RESULT_AVAILABLE:
      return GL_TRUE;  // drawing is synchronous
    default:
      ctx.setError(GL_INVALID_ENUM);
      return std::nullopt;
  }
}

template <typename T>
void getQueryObject(Context& ctx, GLuint id, GLenum pname, T* params) {
  const QueryObject* q = finishedQuery(ctx, id);
  if (!q) return;
  const std::optional<uint64_t> v = queryObjectValue(ctx, *q, pname);
  // A count past the type's range saturates (the GL 1.5 spec does not say;
  // wrapping would report a small count for a huge one).
  if (v && params) *params = static_cast<T>(std::min<uint64_t>(*v, std::numeric_limits<T>::max()));
}

}  // namespace

void genQueries(Context& ctx, GLsizei n, GLuint* ids) {
  if (rejectInsideBeginEnd(ctx)) return;
  if (n < 0) return ctx.setError(GL_INVALID_VALUE);
  if (!ids || n == 0) return;
  BufferObjectState& b = ctx.buffers;
  if (static_cast<size_t>(n) > kMaxQueryNames - b.queries.size() - b.reservedQueries.size())
    return ctx.setError(GL_OUT_OF_MEMORY);
  GLuint candidate = 1;
  for (GLsizei i = 0; i < n; ++i) {
    while (b.queries.count(candidate) || b.reservedQueries.count(candidate)) ++candidate;
    b.reservedQueries.insert(candidate);
    ids[i] = candidate++;
  }
}

void deleteQueries(Context& ctx, GLsizei n, const GLuint* ids) {
  if (rejectInsideBeginEnd(ctx)) return;
  if (n < 0) return ctx.setError(GL_INVALID_VALUE);
  if (!ids) return;
  BufferObjectState& b = ctx.buffers;
  for (GLsizei i = 0; i < n; ++i) {
    if (ids[i] == 0) continue;
    // Deleting the active query ends it, as Mesa does; its count is lost.
    if (ids[i] == b.activeQuery) b.activeQuery = 0;
    b.queries.erase(ids[i]);
    b.reservedQueries.erase(ids[i]);
  }
}

GLboolean isQuery(Context& ctx, GLuint id) {
  if (rejectInsideBeginEnd(ctx)) return GL_FALSE;
  // A generated name is a query object only once glBeginQuery used it.
  return id != 0 && ctx.buffers.queries.count(id) ? GL_TRUE : GL_FALSE;
}

void beginQuery(Context& ctx, GLenum target, GLuint id) {
  if (rejectInsideBeginEnd(ctx)) return;
  if (target != GL_SAMPLES_PASSED) return ctx.setError(GL_INVALID_ENUM);
  BufferObjectState& b = ctx.buffers;
  if (id == 0 || b.activeQuery != 0) return ctx.setError(GL_INVALID_OPERATION);
  if (!b.queries.count(id)) {
    if (b.queries.size() + b.reservedQueries.size() >= kMaxQueryNames)
      return ctx.setError(GL_OUT_OF_MEMORY);
    b.reservedQueries.erase(id);
  }
  b.queries[id].samples = 0;
  b.activeQuery = id;
  b.queryStartCount = ctx.rasterizer.fragmentsWritten();
}

void endQuery(Context& ctx, GLenum target) {
  if (rejectInsideBeginEnd(ctx)) return;
  if (target != GL_SAMPLES_PASSED) return ctx.setError(GL_INVALID_ENUM);
  BufferObjectState& b = ctx.buffers;
  if (b.activeQuery == 0) return ctx.setError(GL_INVALID_OPERATION);
  // Primitives are rasterized when glEnd returns, so the counter is current.
  b.queries[b.activeQuery].samples = ctx.rasterizer.fragmentsWritten() - b.queryStartCount;
  b.activeQuery = 0;
}

void getQueryiv(Context& ctx, GLenum target, GLenum pname, GLint* params) {
  if (rejectInsideBeginEnd(ctx)) return;
  if (target != GL_SAMPLES_PASSED) return ctx.setError(GL_INVALID_ENUM);
  GLint v = 0;
  switch (pname) {
    case GL_QUERY_COUNTER_BITS:
      v = kQueryCounterBits;
      break;
    case GL_CURRENT_QUERY:
      v = static_cast<GLint>(ctx.buffers.activeQuery);
      break;
    default:
      return ctx.setError(GL_INVALID_ENUM);
  }
  if (params) *params = v;
}

void getQueryObjectiv(Context& ctx, GLuint id, GLenum pname, GLint* params) {
  getQueryObject(ctx, id, pname, params);
}

void getQueryObjectuiv(Context& ctx, GLuint id, GLenum pname, GLuint* params) {
  getQueryObject(ctx, id, pname, params);
}

}  // namespace softgl::state
