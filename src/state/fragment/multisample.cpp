// glSampleCoverage: stored for the queries and the attribute stack only
// (multisample_state.hpp says why no fragment stage reads it).
#include "state/fragment/multisample.hpp"

#include <algorithm>
#include <cmath>

#include "state/core/gl_checks.hpp"

namespace softgl::state {

void sampleCoverage(Context& ctx, GLfloat value, GLboolean invert) {
  if (rejectInsideBeginEnd(ctx)) return;
  // The value is clamped to [0, 1]; NaN, which no clamp orders, becomes 0.
  ctx.multisample.coverageValue = std::isnan(value) ? 0.0f : std::clamp(value, 0.0f, 1.0f);
  ctx.multisample.coverageInvert = invert != GL_FALSE;
}

}  // namespace softgl::state
