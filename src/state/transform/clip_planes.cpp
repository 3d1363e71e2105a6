#include "state/transform/clip_planes.hpp"

#include <cmath>

#include "state/core/finite.hpp"
#include "state/core/gl_checks.hpp"

namespace softgl::state {

glm::dvec4 planeToEye(const glm::dvec4& planeObj, const glm::dmat4& modelview) {
  const double det = glm::determinant(modelview);
  glm::dmat4 inv = glm::inverse(modelview);  // adj(M) / det
  if (det == 0.0 || !std::isfinite(det) || !allFinite(inv)) {
    inv = glm::dmat4(1.0);  // no inverse: keep the object-space plane
  }
  // Row vector times matrix == transpose(M^-1) * column vector.
  return planeObj * inv;
}

void clipPlane(Context& ctx, GLenum plane, const std::array<double, 4>& eq) {
  if (rejectInsideBeginEnd(ctx)) return;
  if (plane < GL_CLIP_PLANE0 || plane >= GL_CLIP_PLANE0 + static_cast<GLenum>(kMaxClipPlanes)) {
    ctx.setError(GL_INVALID_ENUM);
    return;
  }
  ctx.transform.clipPlaneEye[plane - GL_CLIP_PLANE0] =
      planeToEye(glm::dvec4(eq[0], eq[1], eq[2], eq[3]), ctx.transform.modelview.top());
  ctx.dirty |= kDirtyTransform;
}

}  // namespace softgl::state
