#pragma once
// Buffer objects (GL 1.5 VBOs) and occlusion queries (issue 7).
#include "state/gl_types.hpp"

namespace softgl::state {

struct BufferObjectState {};

}  // namespace softgl::state
