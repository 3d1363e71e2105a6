// Sampling routines of 1D textures: colour and depth (GL 1.4 depth textures are 1D or 2D).
#include "raster/texture_sampler_select.hpp"
#include "raster/texture_sampling.hpp"

namespace softgl::raster::sampling {

SampleFn select1D(const SamplerPlan& p) {
  return p.depth ? withFilters<TexTarget::T1D, true>(p) : withFilters<TexTarget::T1D, false>(p);
}

}  // namespace softgl::raster::sampling
