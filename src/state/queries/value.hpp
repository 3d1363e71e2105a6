#pragma once
// The value of one state variable, before glGet converts it to the caller's
// type (GL 1.5 §6.1.2). Each group of state answers in its own
// queries/<group>.cpp; queries/get.cpp asks them in turn and converts.
#include <array>
#include <initializer_list>
#include <optional>

#include <glm/glm.hpp>

#include <GL/glext.h>

#include "state/core/context.hpp"

namespace softgl::state {

// How a value converts when it is read with another type.
enum class QueryKind : uint8_t {
  Boolean,     // GL booleans
  Integer,     // integers and enums: exact in every type
  Float,       // real numbers: rounded to the nearest integer by glGetIntegerv
  Normalized,  // colours, normals, depth values: glGetIntegerv maps [-1,1] linearly
               // onto the whole integer range
};

struct QueryValue {
  QueryKind kind = QueryKind::Integer;
  int count = 0;
  std::array<double, 16> v{};
};

using QueryResult = std::optional<QueryValue>;

inline QueryValue makeValue(QueryKind kind, std::initializer_list<double> values) {
  QueryValue q;
  q.kind = kind;
  for (const double x : values) q.v[static_cast<size_t>(q.count++)] = x;
  return q;
}
inline QueryValue boolean(bool b) {
  return makeValue(QueryKind::Boolean, {b ? 1.0 : 0.0});
}
inline QueryValue integer(double i) {
  return makeValue(QueryKind::Integer, {i});
}
inline QueryValue real(double f) {
  return makeValue(QueryKind::Float, {f});
}
template <int N>
QueryValue vec(QueryKind kind, const glm::vec<N, float>& v) {
  QueryValue q;
  q.kind = kind;
  q.count = N;
  for (int i = 0; i < N; ++i) q.v[static_cast<size_t>(i)] = static_cast<double>(v[i]);
  return q;
}
// GL's column-major order: element 4c + r is row r of column c.
inline QueryValue matrix(const glm::dmat4& m, bool transpose) {
  QueryValue q;
  q.kind = QueryKind::Float;
  q.count = 16;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      q.v[static_cast<size_t>(transpose ? 4 * r + c : 4 * c + r)] = m[c][r];
  return q;
}

// The groups, each answering for its own pnames (nullopt: not mine).
QueryResult queryCurrent(Context& ctx, GLenum pname);   // current values, transform, viewport
QueryResult queryLighting(Context& ctx, GLenum pname);  // lighting and shading
QueryResult queryRaster(Context& ctx, GLenum pname);    // points, lines, polygons
QueryResult queryFragment(Context& ctx, GLenum pname);  // per-fragment, framebuffer control, hints
QueryResult queryClient(Context& ctx, GLenum pname);    // arrays, pixel store, lists
QueryResult queryLimits(Context& ctx, GLenum pname);    // implementation and framebuffer limits
QueryResult queryPixels(Context& ctx, GLenum pname);    // pixel transfer, maps, zoom, raster pos
// Fog, alpha test, blending, logic op, point parameters.
QueryResult queryFragmentOps(Context& ctx, GLenum pname);
QueryResult queryTexture(Context& ctx, GLenum pname);   // texture bindings and limits
QueryResult queryModes(Context& ctx, GLenum pname);  // select, feedback, eval grids, attrib stacks
QueryResult queryBuffers(Context& ctx, GLenum pname);   // buffer object bindings
QueryResult queryMultisample(Context& ctx, GLenum pname);  // multisample, compressed formats

// GL 1.5 §6.1.2 conversions, shared with glGetLight/glGetMaterial.
GLint toInteger(QueryKind kind, double v);

}  // namespace softgl::state
