// validate(): the fragment operations after texturing (issue 5).
#include "state/validate.hpp"

namespace softgl::state {

void buildFragmentOps(Context&, pipeline::VertexPlan&, raster::FragmentPlan&) {}

}  // namespace softgl::state
