#pragma once
// Fog, alpha test, stencil, blending, logic op, dither for the span chain (issue 5).
#include <cstdint>

namespace softgl::raster {

struct FragmentOpsPlan {};

}  // namespace softgl::raster
