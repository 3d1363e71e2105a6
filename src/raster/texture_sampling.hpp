#pragma once
// The sampling stage of a live texture unit (GL 1.5 §3.8.8-3.8.9): reads the
// unit's texture coordinates (varyings kTexCoord0 + 4u, perspective-divided
// by the rasterizer) and writes Span::texel[u][0..3] in the TexBaseFormat
// convention of raster/texture_plan.hpp. The routine is a template instance
// for the plan's target, filters, wrap and depth mode, chosen once by
// selectSampler() at validate time.
#include "raster/span.hpp"
#include "raster/texture_plan.hpp"

namespace softgl::raster {

// Picks plan.sample for the plan's target, filters, wrap modes and format.
void selectSampler(SamplerPlan& plan);

// The span stage for unit `unitIndex` (0..3): runs the unit's chosen routine
// (FragmentContext::texture points at the plan the rasterizer copied).
SpanStage samplingStageFor(const TextureUnitPlan& unit, int unitIndex);

namespace sampling {
// Per-target selections (texture_sampling_<target>.cpp).
SampleFn select1D(const SamplerPlan& p);
SampleFn select2D(const SamplerPlan& p);
SampleFn select3D(const SamplerPlan& p);
SampleFn selectCube(const SamplerPlan& p);
}  // namespace sampling

}  // namespace softgl::raster
