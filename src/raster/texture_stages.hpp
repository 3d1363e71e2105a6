#pragma once
// The texture stages of the span chain (issue 4): per live unit, sampling
// (writes Span::texel[u]) then the environment (combines it into the colour).
#include "raster/span.hpp"
#include "raster/texture_plan.hpp"

namespace softgl::raster {

void appendTextureStages(FragmentChain& chain, const TexturePlan& plan);

}  // namespace softgl::raster
