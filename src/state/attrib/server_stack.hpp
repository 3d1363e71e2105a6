#pragma once
// glPushAttrib / glPopAttrib (GL 1.5 §6.1.14, table 6.x attribute columns).
#include "state/core/context.hpp"

namespace softgl::state {

void pushAttrib(Context& ctx, GLbitfield mask);
void popAttrib(Context& ctx);

}  // namespace softgl::state
