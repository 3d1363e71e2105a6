// validate(): the texture plans (issue 4). No unit is live until textures exist.
#include "state/validate.hpp"

namespace softgl::state {

void buildTexturePlans(Context&, pipeline::VertexPlan&, raster::FragmentPlan& fp) {
  fp.texture.liveUnits = 0;
}

}  // namespace softgl::state
