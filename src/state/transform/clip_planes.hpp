#pragma once
// glClipPlane (GL 1.5 §2.12): planes are stored in eye coordinates.
#include <array>

#include "state/core/context.hpp"

namespace softgl::state {

void clipPlane(Context& ctx, GLenum plane, const std::array<double, 4>& equation);

// p_eye = p_obj * M^-1 (row vector). A singular M has no inverse (GL leaves
// the result undefined); the object-space plane is kept so it stays finite.
glm::dvec4 planeToEye(const glm::dvec4& planeObj, const glm::dmat4& modelview);

}  // namespace softgl::state
