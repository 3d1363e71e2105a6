#pragma once
// Helpers of validate() (declared in state/context.hpp), exposed for tests.
#include "state/context.hpp"

namespace softgl::state {

// Inverse transpose of the modelview's upper 3x3; finite even when singular.
glm::mat3 normalMatrixOf(const glm::dmat4& modelview);

}  // namespace softgl::state
