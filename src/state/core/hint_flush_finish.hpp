#pragma once
// glHint, glFlush, glFinish (GL 1.5 §5.6, §5.5).
#include "state/core/context.hpp"

namespace softgl::state {

void hint(Context& ctx, GLenum target, GLenum mode);
void flush(Context& ctx);
void finish(Context& ctx);

}  // namespace softgl::state
