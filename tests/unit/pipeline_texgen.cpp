// Texture coordinates in the vertex stage (GL 1.5 §2.11.4, §2.10.2): each
// texgen mode, the texture matrix, and only the live units written.
#include <gtest/gtest.h>

#include "pipeline/texcoords.hpp"

namespace softgl::pipeline {
namespace {

struct Scene {
  VertexPlan plan;
  VertexBatch batch;
  std::vector<glm::dvec4> eye;
  TexCoordScratch scratch;
  std::vector<raster::Vertex> win;
  void add(glm::vec4 pos, glm::vec3 normal, glm::vec4 tc) {
    batch.position.push_back(pos);
    batch.normal.push_back(normal);
    batch.texcoord[0].push_back(tc);
    eye.push_back(glm::dmat4(plan.modelview) * glm::dvec4(pos));
  }
  glm::vec4 run(std::size_t i, int u = 0) {
    plan.texcoord.needEye = plan.texcoord.needNormal = true;  // as buildTextureEnvPlans would
    win.assign(batch.size(), raster::Vertex{});
    texCoordVertices(plan, batch, eye, scratch, win.data());
    const std::size_t b = std::size_t(raster::kTexCoord0 + 4 * u);
    return {win[i].v[b], win[i].v[b + 1], win[i].v[b + 2], win[i].v[b + 3]};
  }
};

Scene unit0(uint8_t genMask, TexGenMode mode) {
  Scene s;
  s.plan.texcoord.liveUnits = s.plan.texcoord.recordUnits = 1;
  TexCoordUnitPlan& u = s.plan.texcoord.units[0];
  u.genMask = genMask;
  u.mode.fill(mode);
  return s;
}

TEST(PipelineTexgen, PassesCurrentCoordinatesThrough) {
  Scene s = unit0(0, TexGenMode::ObjectLinear);
  s.add({0, 0, 0, 1}, {0, 0, 1}, {0.25f, 0.5f, 0.75f, 2.0f});
  EXPECT_EQ(s.run(0), glm::vec4(0.25f, 0.5f, 0.75f, 2.0f));
}

TEST(PipelineTexgen, ObjectAndEyeLinear) {
  Scene s = unit0(0b0011, TexGenMode::ObjectLinear);
  s.plan.modelview = glm::mat4(1.0f);
  s.plan.modelview[3] = glm::vec4(10, 0, 0, 1);  // eye x = object x + 10
  s.plan.texcoord.units[0].mode[1] = TexGenMode::EyeLinear;
  s.plan.texcoord.units[0].plane[0] = {1, 0, 0, 0.5};
  s.plan.texcoord.units[0].plane[1] = {1, 0, 0, 0};
  s.add({2, 3, 4, 1}, {0, 0, 1}, {9, 9, 7, 1});
  EXPECT_EQ(s.run(0), glm::vec4(2.5f, 12.0f, 7.0f, 1.0f));  // R, Q stay current
}

TEST(PipelineTexgen, SphereReflectionAndNormalMap) {
  Scene s = unit0(0b0011, TexGenMode::SphereMap);
  // Vertex straight ahead of the eye, normal facing it: r = (0,0,1), m = 4.
  s.add({0, 0, -5, 1}, {0, 0, 1}, {0, 0, 0, 1});
  // Normal tilted 45 degrees in x: u = (0,0,-1), n = (h,0,h), r = (1, 0, 0).
  const float h = std::sqrt(0.5f);
  s.add({0, 0, -5, 1}, {h, 0, h}, {0, 0, 0, 1});
  EXPECT_EQ(s.run(0), glm::vec4(0.5f, 0.5f, 0, 1));
  const glm::vec4 t = s.run(1);
  EXPECT_NEAR(t.x, 1.0f / (2.0f * std::sqrt(2.0f)) + 0.5f, 1e-6f);
  EXPECT_NEAR(t.y, 0.5f, 1e-6f);

  s.plan.texcoord.units[0].genMask = 0b0111;
  s.plan.texcoord.units[0].mode.fill(TexGenMode::ReflectionMap);
  const glm::vec4 r = s.run(1);
  EXPECT_NEAR(r.x, 1.0f, 1e-6f);
  EXPECT_NEAR(r.y, 0.0f, 1e-6f);
  EXPECT_NEAR(r.z, 0.0f, 1e-6f);

  s.plan.texcoord.units[0].mode.fill(TexGenMode::NormalMap);
  const glm::vec4 n = s.run(1);
  EXPECT_NEAR(n.x, h, 1e-6f);
  EXPECT_NEAR(n.z, h, 1e-6f);
}

TEST(PipelineTexgen, TextureMatrixAfterGeneration) {
  Scene s = unit0(0b0001, TexGenMode::ObjectLinear);
  TexCoordUnitPlan& u = s.plan.texcoord.units[0];
  u.plane[0] = {1, 0, 0, 0};
  u.matrix = true;
  u.textureMatrix = glm::mat4(2.0f);  // scales s, t, r and q by 2
  s.add({3, 0, 0, 1}, {0, 0, 1}, {0, 1, 0, 1});
  EXPECT_EQ(s.run(0), glm::vec4(6, 2, 0, 2));
}

TEST(PipelineTexgen, OnlyLiveUnitsAreWritten) {
  Scene s;
  s.plan.texcoord.liveUnits = 0b0100;  // unit 2 only, all generated: nothing recorded
  TexCoordUnitPlan& u = s.plan.texcoord.units[2];
  u.genMask = 0xF;
  u.mode.fill(TexGenMode::ObjectLinear);
  u.plane = {glm::dvec4(1, 0, 0, 0), glm::dvec4(0, 1, 0, 0), glm::dvec4(0, 0, 1, 0),
             glm::dvec4(0, 0, 0, 1)};
  s.batch.position.push_back({1, 2, 3, 1});
  s.batch.normal.push_back({0, 0, 1});
  s.eye.push_back({1, 2, 3, 1});
  s.win.assign(1, raster::Vertex{});
  s.win[0].v.fill(-7.0f);
  s.plan.texcoord.needEye = s.plan.texcoord.needNormal = false;  // object linear needs neither
  texCoordVertices(s.plan, s.batch, s.eye, s.scratch, s.win.data());
  EXPECT_EQ(s.win[0].v[raster::kTexCoord0], -7.0f);  // unit 0 untouched
  EXPECT_EQ(s.win[0].v[raster::kTexCoord0 + 8], 1.0f);
  EXPECT_EQ(s.win[0].v[raster::kTexCoord0 + 11], 1.0f);
}

}  // namespace
}  // namespace softgl::pipeline

namespace softgl::pipeline {
namespace {

// selectCoordUnits: the units a consumer reads, which of them glVertex
// records, and whether eye coordinates or normals are needed.
TEST(PipelineTexgen, SelectCoordUnits) {
  TexCoordPlan tp;
  tp.units[1].genMask = 0xF;  // wholly generated: nothing to record
  tp.units[1].mode = {TexGenMode::ObjectLinear, TexGenMode::ObjectLinear, TexGenMode::ObjectLinear,
                      TexGenMode::ObjectLinear};
  tp.units[2].genMask = 0x1;
  tp.units[2].mode[0] = TexGenMode::SphereMap;
  selectCoordUnits(tp, 0x3);
  EXPECT_EQ(tp.liveUnits, 0x3);
  EXPECT_EQ(tp.recordUnits, 0x1);
  EXPECT_FALSE(tp.needEye);
  EXPECT_FALSE(tp.needNormal);
  selectCoordUnits(tp, 0xF);  // every unit, as for the raster position
  EXPECT_EQ(tp.liveUnits, 0xF);
  EXPECT_EQ(tp.recordUnits, 0xD);
  EXPECT_TRUE(tp.needEye);
  EXPECT_TRUE(tp.needNormal);
}

}  // namespace
}  // namespace softgl::pipeline
