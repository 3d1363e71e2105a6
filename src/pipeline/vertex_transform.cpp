#include "pipeline/vertex_transform.hpp"

#include <cmath>

namespace softgl::pipeline {

namespace {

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

}  // namespace

void transformVertices(const VertexPlan& plan, const VertexBatch& batch, bool needEye,
                       ShadedVertices& out) {
  const std::size_t n = batch.size();
  out.clip.resize(n);
  out.outcode.resize(n);
  // Clip coordinates in float with the combined matrix, as Mesa's drivers
  // compute them, so that vertices exactly on a clip plane (a point at the
  // edge of glOrtho's volume) fall on the same side. Where float overflows
  // (object coordinates near 1e38), the double product takes over.
  const glm::mat4 mvp = plan.projection * plan.modelview;
  const glm::dmat4 mvpD = glm::dmat4(plan.projection) * glm::dmat4(plan.modelview);
  for (std::size_t i = 0; i < n; ++i) {
    const glm::vec4 c = mvp * batch.position[i];
    out.clip[i] = finite4(c) ? glm::dvec4(c) : mvpD * glm::dvec4(batch.position[i]);
  }
  if (needEye) {
    const glm::dmat4 mv(plan.modelview);
    out.eye.resize(n);
    for (std::size_t i = 0; i < n; ++i) out.eye[i] = mv * glm::dvec4(batch.position[i]);
  }
  for (std::size_t i = 0; i < n; ++i) out.outcode[i] = frustumOutcode(out.clip[i]);

  if (plan.clipPlaneMask != 0) {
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
  // A vertex with a non-finite coordinate drops every primitive that uses it.
  for (std::size_t i = 0; i < n; ++i)
    if (!finite4(out.clip[i])) out.outcode[i] |= kOutInvalid;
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

}  // namespace softgl::pipeline
