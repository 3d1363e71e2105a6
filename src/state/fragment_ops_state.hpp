#pragma once
// Fog, alpha test, blending, logic op, anti-aliasing, point parameters (issue 5).
#include "state/gl_types.hpp"

namespace softgl::state {

struct FragmentOpsState {};

}  // namespace softgl::state
