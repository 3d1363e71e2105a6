// validate(): only enabled stages appear in the plans, and plans are rebuilt
// only when the dirty bits say so.
#include <cmath>

#include <gtest/gtest.h>

#include "state/transform/clip_planes.hpp"
#include "state/core/enables.hpp"
#include "state/fragment/framebuffer_control.hpp"
#include "state/transform/lighting.hpp"
#include "state/transform/matrices.hpp"
#include "state/rasterization/points_lines_polygons.hpp"
#include "state/core/validate.hpp"

namespace softgl::state {
namespace {

TEST(StateValidate, OnlyEnabledLightsAppearInOrder) {
  Context ctx({});
  setEnabled(ctx, GL_LIGHT2, true);
  setEnabled(ctx, GL_LIGHT5, true);
  lightfv(ctx, GL_LIGHT2, GL_DIFFUSE, {0.2f, 0, 0, 1});
  lightfv(ctx, GL_LIGHT5, GL_DIFFUSE, {0.5f, 0, 0, 1});
  lightf(ctx, GL_LIGHT5, GL_SPOT_CUTOFF, 60);
  validate(ctx);
  EXPECT_FALSE(ctx.vertexPlan.lighting);
  EXPECT_EQ(ctx.vertexPlan.numLights, 0);  // lighting off: no lights
  setEnabled(ctx, GL_LIGHTING, true);
  validate(ctx);
  const pipeline::VertexPlan& vp = ctx.vertexPlan;
  EXPECT_TRUE(vp.lighting);
  ASSERT_EQ(vp.numLights, 2);
  EXPECT_EQ(vp.lights[0].diffuse.r, 0.2f);
  EXPECT_EQ(vp.lights[1].diffuse.r, 0.5f);
  EXPECT_EQ(vp.lights[0].spotCosCutoff, -1.0f);
  EXPECT_NEAR(vp.lights[1].spotCosCutoff, 0.5f, 1e-6f);
  setEnabled(ctx, GL_LIGHT2, false);
  validate(ctx);
  ASSERT_EQ(ctx.vertexPlan.numLights, 1);
  EXPECT_EQ(ctx.vertexPlan.lights[0].diffuse.r, 0.5f);
}

TEST(StateValidate, ClipPlaneMaskFollowsTheEnables) {
  Context ctx({});
  clipPlane(ctx, GL_CLIP_PLANE1, {1, 0, 0, 0});
  clipPlane(ctx, GL_CLIP_PLANE4, {0, 1, 0, 2});
  setEnabled(ctx, GL_CLIP_PLANE4, true);
  validate(ctx);
  EXPECT_EQ(ctx.vertexPlan.clipPlaneMask, 1u << 4);
  EXPECT_EQ(ctx.vertexPlan.clipPlanes[4], glm::vec4(0, 1, 0, 2));
}

TEST(StateValidate, NormalMatrixIsTheInverseTranspose) {
  Context ctx({});
  scale(ctx, 2, 4, 8);
  rotate(ctx, 30, 1, 1, 0);
  validate(ctx);
  const glm::mat3 want = glm::transpose(glm::inverse(glm::mat3(ctx.vertexPlan.modelview)));
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) EXPECT_NEAR(ctx.vertexPlan.normalMatrix[c][r], want[c][r], 1e-6f);
  setEnabled(ctx, GL_RESCALE_NORMAL, true);
  validate(ctx);
  EXPECT_EQ(ctx.vertexPlan.normalMode, pipeline::NormalMode::Rescale);
  setEnabled(ctx, GL_NORMALIZE, true);
  validate(ctx);
  EXPECT_EQ(ctx.vertexPlan.normalMode, pipeline::NormalMode::Normalize);
}

TEST(StateValidate, RescaleFactorUndoesAUniformScale) {
  Context ctx({});
  scale(ctx, 3, 3, 3);
  setEnabled(ctx, GL_RESCALE_NORMAL, true);
  validate(ctx);
  const glm::vec3 n = ctx.vertexPlan.normalMatrix * glm::vec3(0, 0.6f, 0.8f);
  EXPECT_NEAR(glm::length(n) * ctx.vertexPlan.rescaleFactor, 1.0f, 1e-6f);
}

TEST(StateValidate, SingularModelviewGivesAFiniteNormalMatrix) {
  const glm::mat3 n = normalMatrixOf(glm::dmat4(glm::dvec4(1, 0, 0, 0), glm::dvec4(0, 1, 0, 0),
                                                glm::dvec4(0, 0, 0, 0), glm::dvec4(0, 0, 0, 1)));
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) EXPECT_TRUE(std::isfinite(n[c][r]));
  // Flattening z keeps the z normal as the only surviving direction.
  const glm::vec3 z = n * glm::vec3(0, 0, 1);
  EXPECT_GT(std::abs(z.z), 0.0f);
}

TEST(StateValidate, PrimitiveAndFragmentPlans) {
  Context ctx({});
  pointSize(ctx, 1000);
  lineWidth(ctx, 0.25f);
  shadeModel(ctx, GL_FLAT);
  cullFace(ctx, GL_FRONT);
  setEnabled(ctx, GL_CULL_FACE, true);
  polygonMode(ctx, GL_BACK, GL_LINE);
  depthFunc(ctx, GL_GEQUAL);
  setEnabled(ctx, GL_DEPTH_TEST, true);
  colorMask(ctx, true, false, true, false);
  setEnabled(ctx, GL_SCISSOR_TEST, true);
  scissor(ctx, 1, 2, 3, 4);
  StippleBytes s{};
  s[0] = 0x80;  // row 0, x 0
  s[7] = 0x01;  // row 1, x 31
  polygonStipple(ctx, s);
  setEnabled(ctx, GL_POLYGON_STIPPLE, true);
  validate(ctx);
  const raster::PrimitivePlan& pp = ctx.primitivePlan;
  EXPECT_EQ(pp.pointSize, kMaxPointSize);
  EXPECT_EQ(pp.lineWidth, kMinLineWidth);
  EXPECT_TRUE(pp.flatShade);
  EXPECT_TRUE(ctx.vertexPlan.flatShade);
  EXPECT_TRUE(pp.polygonStipple);
  EXPECT_EQ(pp.polygonStipplePattern[0], 0x80000000u);
  EXPECT_EQ(pp.polygonStipplePattern[1], 0x00000001u);
  EXPECT_TRUE(ctx.vertexPlan.cullEnabled);
  EXPECT_EQ(ctx.vertexPlan.cullFace, pipeline::Face::Front);
  EXPECT_EQ(ctx.vertexPlan.polygonModeBack, pipeline::PolygonMode::Line);
  EXPECT_EQ(ctx.vertexPlan.polygonModeFront, pipeline::PolygonMode::Fill);
  const raster::FragmentPlan& fp = ctx.fragmentPlan;
  EXPECT_FALSE(fp.depthTest);  // no framebuffer, so no depth buffer: the test is off
  EXPECT_EQ(fp.depthFunc, raster::CompareFunc::GEqual);
  EXPECT_EQ(fp.colorMask, (std::array<bool, 4>{true, false, true, false}));
  EXPECT_TRUE(fp.scissorTest);
  EXPECT_EQ(fp.scissor.x, 1);
  EXPECT_EQ(fp.scissor.h, 4);
}

TEST(StateValidate, SeparateSpecularTurnsOnTheColourSum) {
  Context ctx({});
  lightModeli(ctx, GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
  validate(ctx);
  EXPECT_FALSE(ctx.fragmentPlan.colorSum);  // lighting is off: no secondary colour
  EXPECT_EQ(ctx.primitivePlan.varyingCount, raster::kColorA + 1);
  setEnabled(ctx, GL_LIGHTING, true);
  validate(ctx);
  EXPECT_TRUE(ctx.vertexPlan.separateSpecular);
  EXPECT_TRUE(ctx.fragmentPlan.colorSum);
  EXPECT_EQ(ctx.primitivePlan.varyingCount, raster::kSecondaryB + 1);
  lightModeli(ctx, GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
  validate(ctx);
  EXPECT_FALSE(ctx.fragmentPlan.colorSum);
  EXPECT_EQ(ctx.primitivePlan.varyingCount, raster::kColorA + 1);
}

TEST(StateValidate, RebuildsOnlyWhatIsDirty) {
  Context ctx({});
  validate(ctx);
  // Poke the plan directly: a validate with nothing dirty must keep it.
  ctx.vertexPlan.numLights = 7;
  ctx.dirty &= ~static_cast<uint32_t>(kDirtyFramebuffer);
  validate(ctx);
  EXPECT_EQ(ctx.vertexPlan.numLights, 7);
  pointSize(ctx, 2);  // primitive state only
  validate(ctx);
  EXPECT_EQ(ctx.vertexPlan.numLights, 7);
  EXPECT_EQ(ctx.primitivePlan.pointSize, 2.0f);
  setEnabled(ctx, GL_LIGHT0, true);
  validate(ctx);
  EXPECT_EQ(ctx.vertexPlan.numLights, 0);  // lighting disabled
}

}  // namespace
}  // namespace softgl::state
