#pragma once
// glViewport and glDepthRange (GL 1.5 §2.11.1).
#include "state/core/context.hpp"

namespace softgl::state {

void viewport(Context& ctx, GLint x, GLint y, GLsizei width, GLsizei height);
void depthRange(Context& ctx, double zNear, double zFar);

}  // namespace softgl::state
