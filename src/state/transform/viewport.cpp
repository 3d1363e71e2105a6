#include "state/transform/viewport.hpp"

#include <algorithm>

#include "state/core/gl_checks.hpp"

namespace softgl::state {

void viewport(Context& ctx, GLint x, GLint y, GLsizei width, GLsizei height) {
  if (rejectInsideBeginEnd(ctx)) return;
  if (width < 0 || height < 0) {
    ctx.setError(GL_INVALID_VALUE);
    return;
  }
  ctx.viewport.x = x;
  ctx.viewport.y = y;
  ctx.viewport.width = std::min<GLsizei>(width, kMaxViewportDim);
  ctx.viewport.height = std::min<GLsizei>(height, kMaxViewportDim);
  ctx.dirty |= kDirtyViewport;
}

void depthRange(Context& ctx, double zNear, double zFar) {
  if (rejectInsideBeginEnd(ctx)) return;
  ctx.viewport.depthNear = std::clamp(zNear, 0.0, 1.0);
  ctx.viewport.depthFar = std::clamp(zFar, 0.0, 1.0);
  ctx.dirty |= kDirtyViewport;
}

}  // namespace softgl::state
