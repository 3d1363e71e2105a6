// validate(): the texture plans (issue 4). No unit is live until textures exist.
#include "state/validate.hpp"

namespace softgl::state {

void buildTexturePlans(Context& ctx, pipeline::VertexPlan& vp, raster::FragmentPlan& fp) {
  fp.texture.liveUnits = 0;
  buildTextureEnvPlans(ctx, vp, fp);
}

}  // namespace softgl::state
