#pragma once
// Current raster position, pixel transfer, pixel maps and zoom (issue 5).
#include "state/gl_types.hpp"

namespace softgl::state {

struct PixelState {};

}  // namespace softgl::state
