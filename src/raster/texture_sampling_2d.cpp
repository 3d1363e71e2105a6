// Sampling routines of 2D textures: colour and depth (GL 1.4 depth textures are 1D or 2D).
#include "raster/texture_sampler_select.hpp"
#include "raster/texture_sampling.hpp"

namespace softgl::raster::sampling {

SampleFn select2D(const SamplerPlan& p) {
  return p.depth ? withFilters<TexTarget::T2D, true>(p) : withFilters<TexTarget::T2D, false>(p);
}

}  // namespace softgl::raster::sampling
