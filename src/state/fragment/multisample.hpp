#pragma once
// glSampleCoverage (GL 1.5 §4.1.3); see multisample_state.hpp.
#include "state/core/context.hpp"

namespace softgl::state {

void sampleCoverage(Context& ctx, GLfloat value, GLboolean invert);

}  // namespace softgl::state
