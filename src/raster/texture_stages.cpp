// Texture stages of the span chain; nothing until units can be live.
#include "raster/texture_stages.hpp"

namespace softgl::raster {

void appendTextureStages(FragmentChain&, const TexturePlan&) {}

}  // namespace softgl::raster
