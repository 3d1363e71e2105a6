// glGet{Boolean,Integer,Float,Double}v, glIsEnabled and glGetError: find the
// state variable in the groups, then convert it (GL 1.5 §6.1.2).
#include <cmath>
#include <limits>

#include "state/core/enables.hpp"
#include "state/core/gl_checks.hpp"
#include "state/queries/commands.hpp"
#include "state/queries/value.hpp"
#include "state/vertex/arrays.hpp"

namespace softgl::state {

namespace {

QueryResult findValue(Context& ctx, GLenum pname) {
  for (auto group : {queryCurrent, queryLighting, queryRaster, queryFragment, queryFragmentOps,
                     queryClient, queryLimits, queryPixels, queryTexture, queryModes, queryBuffers,
                     queryMultisample}) {
    if (QueryResult r = group(ctx, pname)) return r;
  }
  // Every enable is also a boolean state variable.
  if (const std::optional<bool> on = isEnabled(ctx, pname)) return boolean(*on);
  return std::nullopt;
}

// The value, or nullopt after raising the error (Begin/End, unknown pname).
QueryResult lookup(Context& ctx, GLenum pname) {
  if (rejectInsideBeginEnd(ctx)) return std::nullopt;
  QueryResult r = findValue(ctx, pname);
  if (!r) ctx.setError(GL_INVALID_ENUM);
  return r;
}

GLint clampToInt(double v) {
  constexpr double kMin = static_cast<double>(std::numeric_limits<GLint>::min());
  constexpr double kMax = static_cast<double>(std::numeric_limits<GLint>::max());
  if (std::isnan(v)) return 0;
  return static_cast<GLint>(std::clamp(v, kMin, kMax));
}

template <typename T, typename Convert>
void store(Context& ctx, GLenum pname, T* params, Convert convert) {
  const QueryResult r = lookup(ctx, pname);
  if (!r || !params) return;
  for (int i = 0; i < r->count; ++i) params[i] = convert(r->kind, r->v[static_cast<size_t>(i)]);
}

}  // namespace

GLint toInteger(QueryKind kind, double v) {
  switch (kind) {
    case QueryKind::Boolean:
      return v != 0.0 ? 1 : 0;
    case QueryKind::Integer:
      // Masks such as GL_STENCIL_VALUE_MASK are stored as unsigned values;
      // they keep their bit pattern.
      if (v > static_cast<double>(std::numeric_limits<GLint>::max()) && v <= 4294967295.0)
        return static_cast<GLint>(static_cast<uint32_t>(v));
      return clampToInt(v);
    case QueryKind::Float:
      return clampToInt(std::round(v));
    case QueryKind::Normalized:
      // The inverse of table 2.6's signed mapping, c = ((2^32 - 1) f - 1) / 2,
      // rounded half up: 1.0 -> INT_MAX, -1.0 -> INT_MIN, 0 -> 0.
      return clampToInt(std::floor(4294967295.0 * v / 2.0));
  }
  return 0;
}

void getBooleanv(Context& ctx, GLenum pname, GLboolean* params) {
  store(ctx, pname, params, [](QueryKind, double v) -> GLboolean { return v != 0.0; });
}

void getIntegerv(Context& ctx, GLenum pname, GLint* params) {
  store(ctx, pname, params, toInteger);
}

void getFloatv(Context& ctx, GLenum pname, GLfloat* params) {
  store(ctx, pname, params, [](QueryKind, double v) { return static_cast<GLfloat>(v); });
}

void getDoublev(Context& ctx, GLenum pname, GLdouble* params) {
  store(ctx, pname, params, [](QueryKind, double v) { return v; });
}

GLboolean isEnabledQuery(Context& ctx, GLenum cap) {
  if (rejectInsideBeginEnd(ctx)) return GL_FALSE;
  if (const ArrayPointer* a = clientArray(ctx, cap)) return a->enabled;
  if (const std::optional<bool> on = isEnabled(ctx, cap)) return *on;
  ctx.setError(GL_INVALID_ENUM);
  return GL_FALSE;
}

GLenum getError(Context& ctx) {
  if (rejectInsideBeginEnd(ctx)) return GL_NO_ERROR;
  const GLenum e = ctx.error;
  ctx.error = GL_NO_ERROR;
  return e;
}

}  // namespace softgl::state
