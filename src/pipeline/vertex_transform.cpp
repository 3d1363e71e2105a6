#include "pipeline/vertex_transform.hpp"

#include <cmath>
#include <cstddef>
#include <cstring>

#include "pipeline/lanes.hpp"

namespace softgl::pipeline {

namespace {

using F4 = V4<float>;
using D4 = V4<double>;

template <class V>
bool finite4(const V& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z) && std::isfinite(v.w);
}

uint16_t frustumOutcode(const glm::dvec4& c) {
  uint16_t code = 0;
  for (int p = 0; p < kFrustumPlaneCount; ++p)
    if (frustumDistance(c, p) < 0) code |= uint16_t(1u << p);
  return code;
}

// Four consecutive object positions (vertices past the batch's end read as
// (0, 0, 0, 1)), transposed into x, y, z and w lanes.
void loadPositions(const glm::vec4* p, std::size_t avail, F4 out[4]) {
  F4 v[4];
  if (avail >= kLanes) {
#pragma GCC unroll 4
    for (std::size_t k = 0; k < kLanes; ++k) v[k] = load4(&p[k].x);
  } else {
    for (std::size_t k = 0; k < kLanes; ++k)
      v[k] = k < avail ? load4(&p[k].x) : F4{0.0f, 0.0f, 0.0f, 1.0f};
  }
  transpose4(v, out);
}

// Clip coordinates in float with the combined matrix, as Mesa's drivers
// compute them, so that vertices exactly on a clip plane (a point at the
// edge of glOrtho's volume) fall on the same side; the sums are grouped as
// glm groups a matrix-vector product. Returns false when some vertex
// overflows float (object coordinates near 1e38).
bool clipFloat(const glm::mat4& matrix, const VertexBatch& batch, ShadedVertices& out) {
  const std::size_t n = batch.size();
  float* dst[4] = {out.clipFloat[0], out.clipFloat[1], out.clipFloat[2], out.clipFloat[3]};
  F4 m[4][4];  // m[column][row] in every lane, held in registers across the loop
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) m[c][r] = splat4(matrix[c][r]);
  auto finite = F4{} == 0.0f;  // all set
  for (std::size_t i = 0; i < n; i += kLanes) {
    F4 p[4];
    loadPositions(&batch.position[i], n - i, p);
#pragma GCC unroll 4
    for (int r = 0; r < 4; ++r) {
      const F4 c = (m[0][r] * p[0] + m[1][r] * p[1]) + (m[2][r] * p[2] + m[3][r] * p[3]);
      finite &= c - c == 0.0f;
      store4(dst[r] + i, c);
    }
  }
  return (finite[0] & finite[1] & finite[2] & finite[3]) != 0;
}

// Outcodes from float clip coordinates: x < -w has the sign of w + x < 0
// (a rounded sum keeps the sign of the exact one), and w < kMinClipW means
// w <= 0 for a float.
void outcodesFloat(ShadedVertices& out) {
  const float* cx = out.clipFloat[0];
  const float* cy = out.clipFloat[1];
  const float* cz = out.clipFloat[2];
  const float* cw = out.clipFloat[3];
  uint16_t* oc = out.outcode.data();
  for (std::size_t i = 0; i < out.count; i += kLanes) {
    const F4 x = load4(cx + i), y = load4(cy + i), z = load4(cz + i), w = load4(cw + i);
    const F4 nw = -w;
    const auto code = ((x < nw) & 1) | ((x > w) & 2) | ((y < nw) & 4) | ((y > w) & 8) |
                      ((z < nw) & 16) | ((z > w) & 32) | ((w <= 0.0f) & 64);
#pragma GCC unroll 4
    for (std::size_t k = 0; k < kLanes; ++k) oc[i + k] = uint16_t(code[k]);
  }
}

// Every vertex in double: the float products where they are finite (the
// same values), the double product where float overflowed; or the double
// product throughout for VertexPrecision::Double.
void clipDouble(const VertexPlan& plan, const VertexBatch& batch, bool allDouble,
                ShadedVertices& out) {
  const std::size_t n = batch.size();
  const glm::dmat4 mvpD = glm::dmat4(plan.projection) * glm::dmat4(plan.modelview);
  out.useClipDouble = true;
  out.clipDouble.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const glm::dvec4 f(out.clipFloat[0][i], out.clipFloat[1][i], out.clipFloat[2][i],
                       out.clipFloat[3][i]);
    out.clipDouble[i] = !allDouble && finite4(f) ? f : mvpD * glm::dvec4(batch.position[i]);
  }
  for (std::size_t i = 0; i < n; ++i) {
    out.outcode[i] = frustumOutcode(out.clipDouble[i]);
    // A vertex with a non-finite coordinate drops every primitive that uses it.
    if (!finite4(out.clipDouble[i])) out.outcode[i] |= kOutInvalid;
  }
}

void userClipDistances(const VertexPlan& plan, ShadedVertices& out) {
  const std::size_t n = out.count;
  out.userDist.resize(n);
  for (int p = 0; p < 6; ++p) {
    if (!(plan.clipPlaneMask & (1u << p))) continue;
    const glm::dvec4 plane(plan.clipPlanes[std::size_t(p)]);
    const auto bit = uint16_t(1u << (kOutUserShift + p));
    for (std::size_t i = 0; i < n; ++i) {
      const double d = glm::dot(plane, out.eye[i]);
      out.userDist[i][std::size_t(p)] = d;
      if (!(d >= 0)) out.outcode[i] |= bit;  // NaN counts as outside
    }
  }
}

}  // namespace

void transformVertices(const VertexPlan& plan, const VertexBatch& batch, bool needEye,
                       ShadedVertices& out) {
  const std::size_t n = batch.size();
  out.count = n;
  out.clipFloat.ensure(n);
  out.outcode.ensure(n);
  out.useClipDouble = false;
  const bool allDouble = plan.precision == VertexPrecision::Double;
  if (!clipFloat(plan.projection * plan.modelview, batch, out) || allDouble)
    clipDouble(plan, batch, allDouble, out);
  else
    outcodesFloat(out);
  if (needEye) {
    const glm::dmat4 mv(plan.modelview);
    out.eye.resize(n);
    for (std::size_t i = 0; i < n; ++i) out.eye[i] = mv * glm::dvec4(batch.position[i]);
  }
  if (plan.clipPlaneMask != 0) userClipDistances(plan, out);
}

void toWindow(const VertexPlan& plan, const glm::dvec4& clip, raster::Vertex& v) {
  const double invW = 1.0 / clip.w;
  const double halfW = 0.5 * plan.viewportW, halfH = 0.5 * plan.viewportH;
  v.x = float((clip.x * invW + 1.0) * halfW + plan.viewportX);
  v.y = float((clip.y * invW + 1.0) * halfH + plan.viewportY);
  const double zd = clip.z * invW;
  v.z = float(0.5 * (plan.depthFar - plan.depthNear) * zd + 0.5 * (plan.depthNear + plan.depthFar));
  v.invW = float(invW);
}

void windowVertices(const VertexPlan& plan, ShadedVertices& sv) {
  static_assert(offsetof(raster::Vertex, y) == offsetof(raster::Vertex, x) + sizeof(float) &&
                offsetof(raster::Vertex, z) == offsetof(raster::Vertex, x) + 2 * sizeof(float) &&
                offsetof(raster::Vertex, invW) == offsetof(raster::Vertex, x) + 3 * sizeof(float));
  const std::size_t n = sv.count;
  raster::Vertex* win = sv.win.data();
  if (sv.useClipDouble) {
    for (std::size_t i = 0; i < n; ++i)
      if (sv.outcode[i] == 0) toWindow(plan, sv.clipDouble[i], win[i]);
    return;
  }
  // toWindow's arithmetic, four vertices at a time.
  const double halfW = 0.5 * plan.viewportW, halfH = 0.5 * plan.viewportH;
  const double vx = plan.viewportX, vy = plan.viewportY;
  const double zScale = 0.5 * (plan.depthFar - plan.depthNear);
  const double zBias = 0.5 * (plan.depthNear + plan.depthFar);
  for (std::size_t i = 0; i < n; i += kLanes) {
    const D4 x = __builtin_convertvector(load4(sv.clipFloat[0] + i), D4);
    const D4 y = __builtin_convertvector(load4(sv.clipFloat[1] + i), D4);
    const D4 z = __builtin_convertvector(load4(sv.clipFloat[2] + i), D4);
    const D4 w = __builtin_convertvector(load4(sv.clipFloat[3] + i), D4);
    const D4 invW = 1.0 / w;
    const F4 wx = __builtin_convertvector((x * invW + 1.0) * halfW + vx, F4);
    const F4 wy = __builtin_convertvector((y * invW + 1.0) * halfH + vy, F4);
    const F4 wz = __builtin_convertvector(zScale * (z * invW) + zBias, F4);
    const F4 lanes[4] = {wx, wy, wz, __builtin_convertvector(invW, F4)};
    F4 xyzw[4];
    transpose4(lanes, xyzw);
    // win has room for whole lane groups (its lanes past n are scratch).
#pragma GCC unroll 4
    for (std::size_t k = 0; k < kLanes; ++k)
      std::memcpy(reinterpret_cast<char*>(&win[i + k]) + offsetof(raster::Vertex, x), &xyzw[k],
                  sizeof xyzw[k]);
  }
}

}  // namespace softgl::pipeline
