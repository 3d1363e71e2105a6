#pragma once
// glMap1/glMap2 evaluators and the map grids (issue 5).
#include "state/gl_types.hpp"

namespace softgl::state {

struct EvaluatorState {};

}  // namespace softgl::state
