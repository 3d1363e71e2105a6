// Texture stages of the span chain: the sampling stage of every live unit,
// then the environment stages in unit order (GL 1.5 §3.8.15: units apply in
// sequence, each taking the previous unit's result as Cf).
#include "raster/texture_stages.hpp"

#include "raster/texture_env_stages.hpp"
#include "raster/texture_sampling.hpp"

namespace softgl::raster {

namespace {

bool readsPrimary(const TexEnvPlan& e) {
  if (e.mode != TexEnvMode::Combine) return false;
  for (int j = 0; j < 3; ++j)
    if (e.rgbSource[j] == CombineSource::Primary || e.alphaSource[j] == CombineSource::Primary)
      return true;
  return false;
}

}  // namespace

void appendTextureStages(FragmentChain& chain, const TexturePlan& plan) {
  // buildTextureEnvPlans turns PRIMARY_COLOR of the first live unit into
  // PREVIOUS, so the copy is made only when a later unit needs it.
  bool save = false;
  for (int u = 0; u < kTextureUnits; ++u)
    if (plan.liveUnits & (1u << u)) save = save || readsPrimary(plan.units[std::size_t(u)].env);
  if (save) chain.add(savePrimaryStage());
  // Every live unit samples before any environment runs: a GL_TEXTUREn
  // combine source (the crossbar, GL 1.4 §3.8.13) may name a later unit.
  for (int u = 0; u < kTextureUnits; ++u)
    if (plan.liveUnits & (1u << u)) chain.add(samplingStageFor(plan.units[std::size_t(u)], u));
  for (int u = 0; u < kTextureUnits; ++u)
    if (plan.liveUnits & (1u << u)) chain.add(envStageFor(plan.units[std::size_t(u)], u));
}

}  // namespace softgl::raster
