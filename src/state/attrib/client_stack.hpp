#pragma once
// glPushClientAttrib / glPopClientAttrib (GL 1.5 §6.1.14, table 6.x client
// attribute columns).
#include "state/core/context.hpp"

namespace softgl::state {

void pushClientAttrib(Context& ctx, GLbitfield mask);
void popClientAttrib(Context& ctx);

}  // namespace softgl::state
