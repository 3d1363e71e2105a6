// The glEnable/glDisable table: every capability toggles its own state, marks
// its dirty bit, and unknown capabilities leave everything unchanged.
#include <gtest/gtest.h>

#include "state/core/enables.hpp"
#include "state/vertex/immediate_input.hpp"

namespace softgl::state {
namespace {

struct Cap {
  GLenum cap;
  bool initial;
  uint32_t dirty;
};

const Cap kCaps[] = {
    {GL_LIGHTING, false, kDirtyLighting},
    {GL_LIGHT0, false, kDirtyLighting},
    {GL_LIGHT7, false, kDirtyLighting},
    {GL_COLOR_MATERIAL, false, kDirtyLighting},
    {GL_NORMALIZE, false, kDirtyTransform},
    {GL_RESCALE_NORMAL, false, kDirtyTransform},
    {GL_CLIP_PLANE0, false, kDirtyTransform},
    {GL_CLIP_PLANE5, false, kDirtyTransform},
    {GL_CULL_FACE, false, kDirtyPrimitive},
    {GL_POLYGON_OFFSET_FILL, false, kDirtyPrimitive},
    {GL_POLYGON_OFFSET_LINE, false, kDirtyPrimitive},
    {GL_POLYGON_OFFSET_POINT, false, kDirtyPrimitive},
    {GL_LINE_STIPPLE, false, kDirtyPrimitive},
    {GL_POLYGON_STIPPLE, false, kDirtyPrimitive},
    {GL_POINT_SMOOTH, false, kDirtyPrimitive},
    {GL_LINE_SMOOTH, false, kDirtyPrimitive},
    {GL_POLYGON_SMOOTH, false, kDirtyPrimitive},
    {GL_DEPTH_TEST, false, kDirtyFragment},
    {GL_SCISSOR_TEST, false, kDirtyFragment},
    {GL_STENCIL_TEST, false, kDirtyFragment},
    {GL_DITHER, true, kDirtyFragment},
};

TEST(StateEnables, EveryCapabilityHasItsInitialValueAndToggles) {
  for (const Cap& c : kCaps) {
    Context ctx({});
    ASSERT_EQ(isEnabled(ctx, c.cap), std::optional<bool>(c.initial)) << std::hex << c.cap;
    ctx.dirty = 0;
    setEnabled(ctx, c.cap, !c.initial);
    EXPECT_EQ(isEnabled(ctx, c.cap), std::optional<bool>(!c.initial)) << std::hex << c.cap;
    EXPECT_EQ(ctx.dirty & c.dirty, c.dirty) << std::hex << c.cap;
    EXPECT_EQ(ctx.error, GL_NO_ERROR);
    // No other capability moved.
    for (const Cap& o : kCaps) {
      if (o.cap != c.cap) {
        EXPECT_EQ(isEnabled(ctx, o.cap), std::optional<bool>(o.initial));
      }
    }
  }
}

TEST(StateEnables, CapabilitiesMapToTheirStateFields) {
  Context ctx({});
  setEnabled(ctx, GL_LIGHT3, true);
  setEnabled(ctx, GL_CLIP_PLANE2, true);
  setEnabled(ctx, GL_DEPTH_TEST, true);
  EXPECT_TRUE(ctx.lighting.lights[3].enabled);
  EXPECT_TRUE(ctx.transform.clipPlaneEnabled[2]);
  EXPECT_TRUE(ctx.depth.test);
}

TEST(StateEnables, UnknownCapabilitiesAreInvalidEnums) {
  for (GLenum cap : {GLenum{GL_LIGHT0 + kMaxLights}, GLenum{GL_CLIP_PLANE0 + kMaxClipPlanes},
                     GLenum{GL_VERTEX_ARRAY}, GLenum{GL_TRIANGLES}, GLenum{0xFFFFu}}) {
    Context ctx({});
    ctx.dirty = 0;
    setEnabled(ctx, cap, true);
    EXPECT_EQ(ctx.error, GL_INVALID_ENUM) << std::hex << cap;
    EXPECT_EQ(ctx.dirty, 0u);
    EXPECT_FALSE(isEnabled(ctx, cap).has_value());
  }
}

TEST(StateEnables, InsideBeginEndIsAnInvalidOperation) {
  Context ctx({});
  begin(ctx, GL_POINTS);
  setEnabled(ctx, GL_LIGHTING, true);
  EXPECT_EQ(ctx.error, GL_INVALID_OPERATION);
  EXPECT_FALSE(ctx.lighting.enabled);
}

TEST(StateEnables, EnablingColorMaterialCopiesTheCurrentColor) {
  Context ctx({});
  color(ctx, 0.25f, 0.5f, 0.75f, 1.0f);
  EXPECT_FLOAT_EQ(ctx.lighting.material[0].diffuse.r, 0.8f);  // not tracked yet
  setEnabled(ctx, GL_COLOR_MATERIAL, true);
  for (const auto& m : ctx.lighting.material) {
    EXPECT_EQ(m.ambient, glm::vec4(0.25f, 0.5f, 0.75f, 1.0f));
    EXPECT_EQ(m.diffuse, glm::vec4(0.25f, 0.5f, 0.75f, 1.0f));
    EXPECT_EQ(m.specular, glm::vec4(0, 0, 0, 1));
  }
}

}  // namespace
}  // namespace softgl::state
