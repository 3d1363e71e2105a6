#pragma once
// The texture environment stages (GL 1.5 §3.13): combine Span::texel[u] with
// the fragment colour in Span::var, one template instance per unit and mode
// (and base format, or combine functions).
#include "raster/span.hpp"
#include "raster/texture_plan.hpp"

namespace softgl::raster {

SpanStage envStageFor(const TextureUnitPlan& unit, int unitIndex);

// Copies the fragment colour to Span::primary before the first environment,
// for a later unit whose combine reads GL_PRIMARY_COLOR.
SpanStage savePrimaryStage();

}  // namespace softgl::raster
