#pragma once
// Per-unit texture environment, combine and texture coordinate generation (issue 4).
#include "state/gl_types.hpp"

namespace softgl::state {

struct TextureEnvState {};

}  // namespace softgl::state
