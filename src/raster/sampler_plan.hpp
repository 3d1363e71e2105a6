#pragma once
// How one texture unit samples: target, filters, wrap, LOD clamps, the image levels (issue 4).
#include <cstdint>

namespace softgl::raster {

struct SamplerPlan {};

}  // namespace softgl::raster
