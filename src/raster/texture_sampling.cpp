// The sampling stages: one per unit index, each running the routine the plan chose.
#include "raster/texture_sampling.hpp"

namespace softgl::raster {

namespace {

template <int U>
void samplingStage(FragmentContext& ctx, Span& s) {
  const SamplerPlan& p = ctx.texture->units[U].sampler;
  p.sample(p, s, U);
}

}  // namespace

void selectSampler(SamplerPlan& plan) {
  switch (plan.target) {
    case TexTarget::T1D:
      plan.sample = sampling::select1D(plan);
      break;
    case TexTarget::T2D:
      plan.sample = sampling::select2D(plan);
      break;
    case TexTarget::T3D:
      plan.sample = sampling::select3D(plan);
      break;
    case TexTarget::Cube:
      plan.sample = sampling::selectCube(plan);
      break;
  }
}

SpanStage samplingStageFor(const TextureUnitPlan&, int unitIndex) {
  switch (unitIndex) {
    case 0:
      return &samplingStage<0>;
    case 1:
      return &samplingStage<1>;
    case 2:
      return &samplingStage<2>;
    default:
      return &samplingStage<3>;
  }
}

}  // namespace softgl::raster
