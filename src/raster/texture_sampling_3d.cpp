// Sampling routines of 3D textures: colour only.
#include "raster/texture_sampler_select.hpp"
#include "raster/texture_sampling.hpp"

namespace softgl::raster::sampling {

SampleFn select3D(const SamplerPlan& p) {
  return withFilters<TexTarget::T3D, false>(p);
}

}  // namespace softgl::raster::sampling
