// Fog (GL 1.5 §3.10): C' = f C + (1 - f) C_fog on RGB, f clamped to [0,1].
// Per fragment the factor comes from the interpolated fog coordinate; with
// per-vertex fog (GL_FOG_HINT FASTEST) the pipeline interpolates f itself.
#include <cmath>

#include "raster/color_format.hpp"
#include "raster/fragment_ops_stages.hpp"

namespace softgl::raster {
namespace {

template <bool PerVertex, FogMode M>
void fogStage(FragmentContext& ctx, Span& s) {
  const FogStagePlan& fog = ctx.ops->fog;
  // GL leaves start == end undefined; use a scale of 1 there, as Mesa does.
  const float scale = fog.end != fog.start ? 1.0f / (fog.end - fog.start) : 1.0f;
  const float* coord = s.var[kFog];
  float* rgb[3] = {s.var[kColorR], s.var[kColorG], s.var[kColorB]};
  for (int i = 0; i < s.count; ++i) {
    float f;
    if constexpr (PerVertex) {
      f = coord[i];
    } else if constexpr (M == FogMode::Linear) {
      f = (fog.end - coord[i]) * scale;
    } else if constexpr (M == FogMode::Exp) {
      f = std::exp(-fog.density * coord[i]);
    } else {
      const float dc = fog.density * coord[i];
      f = std::exp(-dc * dc);
    }
    f = clamp01(f);
    for (int c = 0; c < 3; ++c)
      rgb[c][i] = f * rgb[c][i] + (1.0f - f) * fog.color[static_cast<std::size_t>(c)];
  }
}

}  // namespace

SpanStage fogStageFor(const FogStagePlan& fog) {
  if (fog.perVertex) return &fogStage<true, FogMode::Linear>;
  switch (fog.mode) {
    case FogMode::Linear:
      return &fogStage<false, FogMode::Linear>;
    case FogMode::Exp:
      return &fogStage<false, FogMode::Exp>;
    case FogMode::Exp2:
      break;
  }
  return &fogStage<false, FogMode::Exp2>;
}

}  // namespace softgl::raster
