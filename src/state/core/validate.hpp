#pragma once
// Helpers of validate() (declared in state/core/context.hpp), exposed for tests.
#include "state/core/context.hpp"

namespace softgl::state {

// Inverse transpose of the modelview's upper 3x3; finite even when singular.
glm::mat3 normalMatrixOf(const glm::dmat4& modelview);

}  // namespace softgl::state

namespace softgl::state {

// Per-area plan builders, each in its own validate_*.cpp, called by validate().
// Texture sampling and environment of the live units, texture matrices and
// texgen (texture/validate.cpp, issue 4); runs on kDirtyTexture|kDirtyTransform.
void buildTexturePlans(Context& ctx, pipeline::VertexPlan& vp, raster::FragmentPlan& fp);
// The environment of each live unit and the vertex stage's texgen and texture
// matrices (texture/validate_env.cpp); buildTexturePlans calls it after it has
// set liveUnits and the base formats.
void buildTextureEnvPlans(Context& ctx, pipeline::VertexPlan& vp, raster::FragmentPlan& fp);
// Leading varying slots the live units' texture coordinates need (0 if none).
int textureVaryings(uint8_t liveUnits);
// Fog, alpha, stencil, blend, logic op, dither (fragment/validate.cpp, issue 5);
// runs with the fragment plan.
void buildFragmentOps(Context& ctx, pipeline::VertexPlan& vp, raster::FragmentPlan& fp);
// The colour buffers glDrawBuffer selects on the bound drawable (raster::DrawBuffers).
uint8_t drawBuffersOf(const Context& ctx);

}  // namespace softgl::state
