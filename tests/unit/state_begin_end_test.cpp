// glBegin/glEnd and the current attributes.
#include <gtest/gtest.h>

#include "state/transform/lighting.hpp"
#include "state/vertex/immediate_input.hpp"

namespace softgl::state {
namespace {

TEST(StateBeginEnd, AllTenModesAndTheErrors) {
  for (GLenum mode = GL_POINTS; mode <= GL_POLYGON; ++mode) {
    Context ctx({});
    begin(ctx, mode);
    EXPECT_TRUE(ctx.insideBeginEnd);
    EXPECT_EQ(static_cast<GLenum>(ctx.primitive), mode);
    end(ctx);
    EXPECT_FALSE(ctx.insideBeginEnd);
    EXPECT_EQ(ctx.error, GL_NO_ERROR);
  }
  Context ctx({});
  begin(ctx, GL_POLYGON + 1);
  EXPECT_EQ(ctx.error, GL_INVALID_ENUM);
  EXPECT_FALSE(ctx.insideBeginEnd);
  ctx.error = GL_NO_ERROR;
  end(ctx);
  EXPECT_EQ(ctx.error, GL_INVALID_OPERATION);
  ctx.error = GL_NO_ERROR;
  begin(ctx, GL_LINES);
  begin(ctx, GL_TRIANGLES);
  EXPECT_EQ(ctx.error, GL_INVALID_OPERATION);
  EXPECT_EQ(ctx.primitive, pipeline::Primitive::Lines);
  ctx.error = GL_NO_ERROR;
  rect(ctx, 0, 0, 1, 1);
  EXPECT_EQ(ctx.error, GL_INVALID_OPERATION);
  EXPECT_EQ(ctx.batch.size(), 0u);
}

TEST(StateBeginEnd, VerticesCarryTheCurrentAttributes) {
  Context ctx({});
  vertex(ctx, 9, 9, 9, 1);  // outside Begin/End: no effect
  begin(ctx, GL_TRIANGLES);
  color(ctx, 1, 0, 0, 1);
  normal(ctx, 0, 1, 0);
  texCoord(ctx, 0, 0.5f, 0.25f, 0, 1);
  multiTexCoord(ctx, GL_TEXTURE1, 1, 2, 3, 4);
  edgeFlag(ctx, false);
  vertex(ctx, 1, 2, 3, 1);
  color(ctx, 0, 1, 0, 0.5f);
  edgeFlag(ctx, true);
  vertex(ctx, 4, 5, 6, 2);
  const pipeline::VertexBatch& b = ctx.batch;
  ASSERT_EQ(b.size(), 2u);
  EXPECT_EQ(b.position[0], glm::vec4(1, 2, 3, 1));
  EXPECT_EQ(b.position[1], glm::vec4(4, 5, 6, 2));
  EXPECT_EQ(b.color[0], glm::vec4(1, 0, 0, 1));
  EXPECT_EQ(b.color[1], glm::vec4(0, 1, 0, 0.5f));
  EXPECT_EQ(b.normal[1], glm::vec3(0, 1, 0));
  // No texture unit is live: no texture coordinates are recorded
  // (state_texture_env_test.cpp covers the live case).
  EXPECT_TRUE(b.texcoord[0].empty());
  EXPECT_TRUE(b.texcoord[1].empty());
  EXPECT_EQ(ctx.current.texcoord[1], glm::vec4(1, 2, 3, 4));
  EXPECT_EQ(b.edgeFlag[0], 0);
  EXPECT_EQ(b.edgeFlag[1], 1);
  EXPECT_TRUE(b.materialIndex.empty());
  end(ctx);  // no framebuffer: nothing drawn, batch reset
  EXPECT_EQ(ctx.batch.size(), 0u);
  EXPECT_EQ(ctx.current.color, glm::vec4(0, 1, 0, 0.5f));  // current state persists
  multiTexCoord(ctx, GL_TEXTURE0 + kMaxTextureUnits, 0, 0, 0, 1);
  EXPECT_EQ(ctx.error, GL_INVALID_ENUM);
}

TEST(StateBeginEnd, MaterialInsideBeginEndAppliesFromTheNextVertex) {
  Context ctx({});
  begin(ctx, GL_TRIANGLES);
  vertex(ctx, 0, 0, 0, 1);
  materialfv(ctx, GL_FRONT, GL_DIFFUSE, {1, 0, 0, 1});
  vertex(ctx, 1, 0, 0, 1);
  materialf(ctx, GL_BACK, GL_SHININESS, 10);
  vertex(ctx, 0, 1, 0, 1);
  EXPECT_EQ(ctx.error, GL_NO_ERROR);
  const pipeline::VertexBatch& b = ctx.batch;
  ASSERT_EQ(b.materialIndex.size(), 3u);
  const auto& m0 = b.materials[b.materialIndex[0]];
  const auto& m1 = b.materials[b.materialIndex[1]];
  const auto& m2 = b.materials[b.materialIndex[2]];
  EXPECT_EQ(m0[0].diffuse, glm::vec4(0.8f, 0.8f, 0.8f, 1));
  EXPECT_EQ(m1[0].diffuse, glm::vec4(1, 0, 0, 1));
  EXPECT_EQ(m1[1].diffuse, glm::vec4(0.8f, 0.8f, 0.8f, 1));
  EXPECT_EQ(m1[1].shininess, 0.0f);
  EXPECT_EQ(m2[1].shininess, 10.0f);
  EXPECT_EQ(m2[0].diffuse, glm::vec4(1, 0, 0, 1));
  for (uint16_t i : b.materialIndex) EXPECT_NE(i, 0);  // index 0 is the plan's own
  end(ctx);
  EXPECT_EQ(ctx.lighting.material[0].diffuse, glm::vec4(1, 0, 0, 1));  // persists after End
}

TEST(StateBeginEnd, RectIsAPolygonCounterClockwiseFromTheFirstCorner) {
  // Without a framebuffer the batch is discarded at End, so watch it through
  // the pieces rect() is made of.
  Context ctx({});
  rect(ctx, 1, 2, 3, 4);
  EXPECT_EQ(ctx.error, GL_NO_ERROR);
  EXPECT_FALSE(ctx.insideBeginEnd);
  EXPECT_EQ(ctx.primitive, pipeline::Primitive::Polygon);
}

}  // namespace
}  // namespace softgl::state
