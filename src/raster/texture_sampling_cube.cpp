// Sampling routines of Cube textures: colour only.
#include "raster/texture_sampler_select.hpp"
#include "raster/texture_sampling.hpp"

namespace softgl::raster::sampling {

SampleFn selectCube(const SamplerPlan& p) {
  return withFilters<TexTarget::Cube, false>(p);
}

}  // namespace softgl::raster::sampling
