#pragma once
// Texture objects, bindings per unit and target, unit enables (issue 4).
#include "state/gl_types.hpp"

namespace softgl::state {

struct TextureObjectState {};

}  // namespace softgl::state
