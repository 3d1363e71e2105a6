// glPushAttrib / glPopAttrib: each bit restores its own groups and no others.
#include <gtest/gtest.h>

#include "state/attrib/server_stack.hpp"
#include "state/attrib/client_stack.hpp"
#include "state/core/enables.hpp"
#include "state/fragment/framebuffer_control.hpp"
#include "state/transform/lighting.hpp"
#include "state/transform/matrices.hpp"
#include "state/rasterization/points_lines_polygons.hpp"
#include "state/vertex/immediate_input.hpp"
#include "state/transform/viewport.hpp"

namespace softgl::state {
namespace {

TEST(StateAttribStack, RestoresOnlyTheMaskedGroups) {
  Context ctx({});
  pushAttrib(ctx, GL_LIGHTING_BIT | GL_ENABLE_BIT | GL_POLYGON_STIPPLE_BIT);
  lightfv(ctx, GL_LIGHT0, GL_DIFFUSE, {0.5f, 0.5f, 0.5f, 1});
  shadeModel(ctx, GL_FLAT);
  setEnabled(ctx, GL_DEPTH_TEST, true);
  setEnabled(ctx, GL_LIGHT4, true);
  StippleBytes s{};
  polygonStipple(ctx, s);
  pointSize(ctx, 3);                    // POINT_BIT: not pushed
  depthFunc(ctx, GL_GREATER);           // DEPTH_BUFFER_BIT: not pushed
  polygonMode(ctx, GL_FRONT, GL_LINE);  // POLYGON_BIT: not pushed
  ctx.dirty = 0;
  popAttrib(ctx);
  EXPECT_EQ(ctx.error, GL_NO_ERROR);
  EXPECT_EQ(ctx.lighting.lights[0].diffuse, glm::vec4(1, 1, 1, 1));
  EXPECT_EQ(ctx.lighting.shadeModel, static_cast<GLenum>(GL_SMOOTH));
  EXPECT_FALSE(ctx.depth.test);
  EXPECT_FALSE(ctx.lighting.lights[4].enabled);
  EXPECT_EQ(ctx.polygon.stipple[0], 0xFF);
  EXPECT_EQ(ctx.point.size, 3.0f);
  EXPECT_EQ(ctx.depth.func, static_cast<GLenum>(GL_GREATER));
  EXPECT_EQ(ctx.polygon.modeFront, static_cast<GLenum>(GL_LINE));
  EXPECT_NE(ctx.dirty & kDirtyLighting, 0u);
}

TEST(StateAttribStack, TransformBitKeepsTheMatricesAndPolygonBitThePattern) {
  Context ctx({});
  pushAttrib(ctx, GL_TRANSFORM_BIT | GL_POLYGON_BIT | GL_VIEWPORT_BIT | GL_COLOR_BUFFER_BIT);
  matrixMode(ctx, GL_PROJECTION);
  translate(ctx, 1, 0, 0);
  setEnabled(ctx, GL_NORMALIZE, true);
  cullFace(ctx, GL_FRONT);
  StippleBytes s{};
  polygonStipple(ctx, s);
  viewport(ctx, 1, 2, 3, 4);
  clearColor(ctx, 1, 1, 1, 1);
  readBuffer(ctx, GL_LEFT);  // PIXEL_MODE_BIT, not COLOR_BUFFER_BIT
  popAttrib(ctx);
  EXPECT_EQ(ctx.transform.matrixMode, static_cast<GLenum>(GL_MODELVIEW));
  EXPECT_EQ(ctx.transform.projection.top()[3][0], 1.0);  // matrices are not attributes
  EXPECT_FALSE(ctx.transform.normalize);
  EXPECT_EQ(ctx.polygon.cullFace, static_cast<GLenum>(GL_BACK));
  EXPECT_EQ(ctx.polygon.stipple[0], 0);  // the pattern is GL_POLYGON_STIPPLE_BIT
  EXPECT_EQ(ctx.viewport.width, 0);
  EXPECT_EQ(ctx.colorBuffer.clearColor, glm::vec4(0));
  EXPECT_EQ(ctx.colorBuffer.readBuffer, static_cast<GLenum>(GL_LEFT));
}

TEST(StateAttribStack, DepthLimitAndErrors) {
  Context ctx({});
  popAttrib(ctx);
  EXPECT_EQ(ctx.error, GL_STACK_UNDERFLOW);
  ctx.error = GL_NO_ERROR;
  for (int i = 0; i < kMaxAttribStackDepth; ++i) pushAttrib(ctx, GL_ALL_ATTRIB_BITS);
  EXPECT_EQ(ctx.error, GL_NO_ERROR);
  pushAttrib(ctx, GL_CURRENT_BIT);
  EXPECT_EQ(ctx.error, GL_STACK_OVERFLOW);
  EXPECT_EQ(static_cast<int>(ctx.attribStack.size()), kMaxAttribStackDepth);
  ctx.error = GL_NO_ERROR;
  begin(ctx, GL_POINTS);
  popAttrib(ctx);
  EXPECT_EQ(ctx.error, GL_INVALID_OPERATION);
  EXPECT_EQ(static_cast<int>(ctx.attribStack.size()), kMaxAttribStackDepth);
  end(ctx);
}

TEST(StateAttribStack, CurrentBitRestoresTheCurrentAttributes) {
  Context ctx({});
  color(ctx, 0.5f, 0.5f, 0.5f, 0.5f);
  pushAttrib(ctx, GL_CURRENT_BIT);
  color(ctx, 1, 0, 0, 1);
  normal(ctx, 1, 0, 0);
  popAttrib(ctx);
  EXPECT_EQ(ctx.current.color, glm::vec4(0.5f));
  EXPECT_EQ(ctx.current.normal, glm::vec3(0, 0, 1));
}

TEST(StateAttribStack, EvalBitAndEnableBitRestoreTheMapEnables) {
  Context ctx({});
  pushAttrib(ctx, GL_EVAL_BIT);
  setEnabled(ctx, GL_MAP2_VERTEX_4, true);
  setEnabled(ctx, GL_AUTO_NORMAL, true);
  ctx.evaluators.attribs.grid1n = 5;
  popAttrib(ctx);
  EXPECT_FALSE(ctx.evaluators.attribs.map2Enabled[kEvalVertex4]);
  EXPECT_FALSE(ctx.evaluators.attribs.autoNormal);
  EXPECT_EQ(ctx.evaluators.attribs.grid1n, 1);
  pushAttrib(ctx, GL_ENABLE_BIT);
  setEnabled(ctx, GL_MAP1_INDEX, true);
  popAttrib(ctx);
  EXPECT_FALSE(ctx.evaluators.attribs.map1Enabled[kEvalIndex]);
}

TEST(StateAttribStack, ClientStackRestoresPixelStoreAndArrays) {
  Context ctx({});
  popClientAttrib(ctx);
  EXPECT_EQ(ctx.error, GL_STACK_UNDERFLOW);
  ctx.error = GL_NO_ERROR;
  pushClientAttrib(ctx, GL_CLIENT_PIXEL_STORE_BIT);
  ctx.pixelStore.unpack.alignment = 1;
  ctx.arrays.vertex.enabled = true;
  popClientAttrib(ctx);
  EXPECT_EQ(ctx.pixelStore.unpack.alignment, 4);
  EXPECT_TRUE(ctx.arrays.vertex.enabled);
  pushClientAttrib(ctx, GL_CLIENT_ALL_ATTRIB_BITS);
  ctx.arrays.vertex.enabled = false;
  popClientAttrib(ctx);
  EXPECT_TRUE(ctx.arrays.vertex.enabled);
  for (int i = 0; i < kMaxClientAttribStackDepth; ++i) pushClientAttrib(ctx, 0);
  EXPECT_EQ(ctx.error, GL_NO_ERROR);
  pushClientAttrib(ctx, 0);
  EXPECT_EQ(ctx.error, GL_STACK_OVERFLOW);
}

}  // namespace
}  // namespace softgl::state
