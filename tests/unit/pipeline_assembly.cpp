// Primitive assembly: decomposition of the ten primitive types, provoking
// vertices, facing and culling, polygon modes with edge flags, polygon offset.
#include <cmath>
#include <set>

#include <gtest/gtest.h>

#include <ostream>

#include "pipeline/assembly.hpp"
#include "pipeline/primitive_output.hpp"
#include "pipeline_test_support.hpp"

namespace softgl::pipeline {
namespace {

using test::addVertex;
using test::draw;
using test::RecordingSink;

// n vertices on a circle (a convex CCW polygon), vertex i with red = i / 100
// so a colour names the vertex it came from.
VertexBatch circle(int n) {
  VertexBatch b;
  for (int i = 0; i < n; ++i) {
    const float a = 2.0f * std::acos(-1.0f) * float(i) / float(n);
    addVertex(b, 0.8f * std::cos(a), 0.8f * std::sin(a), float(i) / 100.0f);
  }
  return b;
}

// A zig-zag strip of n vertices: (i/2, i%2) scaled into the viewport.
VertexBatch zigzag(int n) {
  VertexBatch b;
  for (int i = 0; i < n; ++i)
    addVertex(b, -0.9f + 0.1f * float(i / 2), -0.5f + float(i % 2), float(i) / 100.0f);
  return b;
}

int vertexId(const raster::Vertex& v) {
  return int(std::lround(v.v[raster::kColorR] * 100.0f));
}

std::vector<int> firstVertexIds(const RecordingSink& s) {
  std::vector<int> ids;
  for (const auto& t : s.triangles) ids.push_back(vertexId(t.v[0]));
  for (const auto& l : s.lines) ids.push_back(vertexId(l.v[0]));
  return ids;
}

struct ProvokingCase {
  Primitive prim;
  int count;
  std::vector<int> expected;  // colour of the first vertex of each primitive sent
  bool strip;                 // vertices from zigzag(), else circle()
};

// A stable, readable name for ctest (the default prints the vector's heap address).
void PrintTo(const ProvokingCase& c, std::ostream* os) {
  *os << "primitive " << static_cast<int>(c.prim) << ", " << c.count << " vertices";
}

class PipelineProvoking : public ::testing::TestWithParam<ProvokingCase> {};

TEST_P(PipelineProvoking, FlatShadingUsesTable2_9) {
  const ProvokingCase& c = GetParam();
  VertexPlan plan = test::basicPlan();
  plan.flatShade = true;
  const VertexBatch b = c.strip ? zigzag(c.count) : circle(c.count);
  const RecordingSink s = draw(plan, c.prim, b);
  EXPECT_EQ(firstVertexIds(s), c.expected);
}

INSTANTIATE_TEST_SUITE_P(AllTypes, PipelineProvoking,
                         ::testing::Values(
                             // Incomplete trailing primitives are dropped in each case.
                             ProvokingCase{Primitive::Lines, 5, {1, 3}, false},
                             ProvokingCase{Primitive::LineStrip, 4, {1, 2, 3}, false},
                             ProvokingCase{Primitive::LineLoop, 4, {1, 2, 3, 0}, false},
                             ProvokingCase{Primitive::Triangles, 8, {2, 5}, false},
                             ProvokingCase{Primitive::TriangleStrip, 5, {2, 3, 4}, true},
                             ProvokingCase{Primitive::TriangleFan, 5, {2, 3, 4}, false},
                             ProvokingCase{Primitive::Quads, 11, {3, 3, 7, 7}, false},
                             ProvokingCase{Primitive::QuadStrip, 7, {3, 3, 5, 5}, true},
                             ProvokingCase{Primitive::Polygon, 5, {0, 0, 0}, false}));

TEST(PipelineAssembly, SmoothShadingKeepsEachVertexColour) {
  VertexPlan plan = test::basicPlan();
  const RecordingSink s = draw(plan, Primitive::Triangles, circle(3));
  ASSERT_EQ(s.triangles.size(), 1u);
  EXPECT_EQ(vertexId(s.triangles[0].v[0]), 0);
  EXPECT_EQ(vertexId(s.triangles[0].v[1]), 1);
  EXPECT_EQ(vertexId(s.triangles[0].v[2]), 2);
}

std::set<int> idSet(const test::RecordedTriangle& t) {
  return {vertexId(t.v[0]), vertexId(t.v[1]), vertexId(t.v[2])};
}

TEST(PipelineAssembly, QuadsSplitAlongTheV1V3Diagonal) {
  const RecordingSink s = draw(test::basicPlan(), Primitive::Quads, circle(4));
  ASSERT_EQ(s.triangles.size(), 2u);
  EXPECT_EQ(idSet(s.triangles[0]), (std::set<int>{1, 2, 3}));
  EXPECT_EQ(idSet(s.triangles[1]), (std::set<int>{0, 1, 3}));
}

TEST(PipelineAssembly, QuadStripSplitsAlongTheV0V3Diagonal) {
  const RecordingSink s = draw(test::basicPlan(), Primitive::QuadStrip, zigzag(4));
  ASSERT_EQ(s.triangles.size(), 2u);
  EXPECT_EQ(idSet(s.triangles[0]), (std::set<int>{0, 1, 3}));
  EXPECT_EQ(idSet(s.triangles[1]), (std::set<int>{0, 2, 3}));
}

TEST(PipelineAssembly, StripsKeepOneWinding) {
  const VertexPlan plan = test::basicPlan();
  for (Primitive prim : {Primitive::TriangleStrip, Primitive::QuadStrip}) {
    const RecordingSink s = draw(plan, prim, zigzag(9));
    ASSERT_FALSE(s.triangles.empty());
    const bool positive = s.triangles[0].area2() > 0;
    for (const auto& t : s.triangles) EXPECT_EQ(t.area2() > 0, positive);
  }
  const RecordingSink fan = draw(plan, Primitive::TriangleFan, circle(7));
  for (const auto& t : fan.triangles) EXPECT_GT(t.area2(), 0);
}

TEST(PipelineAssembly, TooFewVerticesDrawNothing) {
  const VertexPlan plan = test::basicPlan();
  EXPECT_TRUE(draw(plan, Primitive::Triangles, circle(2)).triangles.empty());
  EXPECT_TRUE(draw(plan, Primitive::TriangleStrip, circle(2)).triangles.empty());
  EXPECT_TRUE(draw(plan, Primitive::Quads, circle(3)).triangles.empty());
  EXPECT_TRUE(draw(plan, Primitive::QuadStrip, circle(3)).triangles.empty());
  EXPECT_TRUE(draw(plan, Primitive::Polygon, circle(2)).triangles.empty());
  EXPECT_TRUE(draw(plan, Primitive::LineLoop, circle(1)).lines.empty());
  EXPECT_TRUE(draw(plan, Primitive::Lines, circle(1)).lines.empty());
}

TEST(PipelineAssembly, LineStippleResets) {
  const VertexPlan plan = test::basicPlan();
  EXPECT_EQ(draw(plan, Primitive::Lines, circle(4)).events,
            (std::vector<char>{'R', 'L', 'R', 'L'}));
  EXPECT_EQ(draw(plan, Primitive::LineStrip, circle(3)).events, (std::vector<char>{'R', 'L', 'L'}));
  EXPECT_EQ(draw(plan, Primitive::LineLoop, circle(3)).events,
            (std::vector<char>{'R', 'L', 'L', 'L'}));
}

TEST(PipelineFacing, CullingByFaceAndFrontFace) {
  VertexPlan plan = test::basicPlan();
  const VertexBatch ccw = circle(3);
  plan.cullEnabled = true;
  plan.cullFace = Face::Back;
  EXPECT_EQ(draw(plan, Primitive::Triangles, ccw).triangles.size(), 1u);
  plan.cullFace = Face::Front;
  EXPECT_EQ(draw(plan, Primitive::Triangles, ccw).triangles.size(), 0u);
  plan.frontFaceCCW = false;  // now the CCW triangle is a back face
  EXPECT_EQ(draw(plan, Primitive::Triangles, ccw).triangles.size(), 1u);
  plan.cullFace = Face::FrontAndBack;
  EXPECT_EQ(draw(plan, Primitive::Triangles, ccw).triangles.size(), 0u);
  // Culling all faces still draws points and lines.
  EXPECT_EQ(draw(plan, Primitive::Points, ccw).points.size(), 3u);
  EXPECT_EQ(draw(plan, Primitive::LineLoop, ccw).lines.size(), 3u);
}

TEST(PipelineFacing, FacingOfAClippedPolygonComesFromHomogeneousArea) {
  // A CCW triangle with a vertex behind the eye (w < 0): the window-space
  // divide of that vertex would flip the winding; the clipped part must
  // still be front-facing.
  VertexPlan plan = test::basicPlan();
  plan.cullEnabled = true;
  plan.cullFace = Face::Back;
  VertexBatch b;
  addVertex(b, glm::vec4(-0.5f, -0.5f, 0, 1));
  addVertex(b, glm::vec4(0.5f, -0.5f, 0, 1));
  addVertex(b, glm::vec4(0, 0.5f, 0, -0.2f));
  const RecordingSink s = draw(plan, Primitive::Triangles, b);
  EXPECT_FALSE(s.triangles.empty());
  plan.cullFace = Face::Front;
  EXPECT_TRUE(draw(plan, Primitive::Triangles, b).triangles.empty());
}

TEST(PipelineFacing, TwoSidedLightingPicksBackColours) {
  VertexPlan plan = test::basicPlan();
  plan.lighting = true;
  plan.twoSide = true;
  plan.numLights = 0;
  plan.lightModelAmbient = glm::vec4(0, 0, 0, 1);
  plan.material[0].emission = glm::vec4(1, 0, 0, 1);
  plan.material[1].emission = glm::vec4(0, 1, 0, 1);
  VertexBatch b = circle(3);
  RecordingSink s = draw(plan, Primitive::Triangles, b);
  ASSERT_EQ(s.triangles.size(), 1u);
  EXPECT_FLOAT_EQ(s.triangles[0].v[0].v[raster::kColorR], 1.0f);
  plan.frontFaceCCW = false;
  s = draw(plan, Primitive::Triangles, b);
  ASSERT_EQ(s.triangles.size(), 1u);
  EXPECT_FLOAT_EQ(s.triangles[0].v[0].v[raster::kColorR], 0.0f);
  EXPECT_FLOAT_EQ(s.triangles[0].v[2].v[raster::kColorG], 1.0f);
  // Lines always take the front colour.
  s = draw(plan, Primitive::Lines, b);
  EXPECT_FLOAT_EQ(s.lines[0].v[0].v[raster::kColorR], 1.0f);
}

TEST(PipelinePolygonMode, LineModeDrawsFlaggedEdgesWithOneStippleReset) {
  VertexPlan plan = test::basicPlan();
  plan.polygonModeFront = PolygonMode::Line;
  VertexBatch b = circle(4);
  b.edgeFlag[1] = 0;  // edge v1 -> v2 is not a boundary
  const RecordingSink s = draw(plan, Primitive::Quads, b);
  EXPECT_TRUE(s.triangles.empty());
  ASSERT_EQ(s.lines.size(), 3u);
  EXPECT_EQ(vertexId(s.lines[0].v[0]), 0);
  EXPECT_EQ(vertexId(s.lines[0].v[1]), 1);
  EXPECT_EQ(vertexId(s.lines[1].v[0]), 2);
  EXPECT_EQ(vertexId(s.lines[2].v[1]), 0);
  // The counter restarts at the polygon's first edge only (GL 1.5 §3.5.4).
  EXPECT_EQ(s.events, (std::vector<char>{'R', 'L', 'L', 'L'}));
}

TEST(PipelinePolygonMode, StripsIgnoreEdgeFlags) {
  VertexPlan plan = test::basicPlan();
  plan.polygonModeFront = plan.polygonModeBack = PolygonMode::Line;
  VertexBatch b = zigzag(4);
  for (auto& e : b.edgeFlag) e = 0;
  EXPECT_EQ(draw(plan, Primitive::TriangleStrip, b).lines.size(), 6u);
  EXPECT_EQ(draw(plan, Primitive::QuadStrip, b).lines.size(), 4u);  // the quad outline
  EXPECT_EQ(draw(plan, Primitive::Triangles, b).lines.size(), 0u);
}

TEST(PipelinePolygonMode, PointModeAndPerFaceModes) {
  VertexPlan plan = test::basicPlan();
  plan.polygonModeFront = PolygonMode::Point;
  plan.polygonModeBack = PolygonMode::Fill;
  VertexBatch b = circle(5);
  b.edgeFlag[2] = 0;
  RecordingSink s = draw(plan, Primitive::Polygon, b);
  EXPECT_EQ(s.points.size(), 4u);
  EXPECT_TRUE(s.triangles.empty());
  plan.frontFaceCCW = false;  // back face now: filled
  s = draw(plan, Primitive::Polygon, b);
  EXPECT_TRUE(s.points.empty());
  EXPECT_EQ(s.triangles.size(), 3u);
}

TEST(PipelinePolygonOffset, SlopeAndUnits) {
  VertexPlan plan = test::basicPlan();
  plan.offsetFactor = 2.0f;
  plan.offsetUnits = 3.0f;
  plan.depthBits = 16;
  VertexBatch b;
  // Window z rises 0.5 over 100 pixels in x, 0.25 over 100 in y.
  addVertex(b, glm::vec4(-1, -1, -0.5f, 1));
  addVertex(b, glm::vec4(1, -1, 0.5f, 1));
  addVertex(b, glm::vec4(-1, 1, 0.0f, 1));
  RecordingSink s = draw(plan, Primitive::Triangles, b);
  ASSERT_EQ(s.triangles.size(), 1u);
  EXPECT_EQ(s.triangles[0].offset, 0.0f);  // offsetFill is off
  plan.offsetFill = true;
  s = draw(plan, Primitive::Triangles, b);
  const double expected = 2.0 * (0.5 / 100.0) + 3.0 / 65536.0;
  EXPECT_NEAR(s.triangles[0].offset, expected, 1e-7);
  // Line mode uses the line enable.
  plan.polygonModeFront = PolygonMode::Line;
  s = draw(plan, Primitive::Triangles, b);
  ASSERT_EQ(s.lines.size(), 3u);
  EXPECT_EQ(s.lines[0].offset, 0.0f);
  plan.offsetLine = true;
  s = draw(plan, Primitive::Triangles, b);
  EXPECT_NEAR(s.lines[0].offset, expected, 1e-7);
  // GL_LINES are not polygons: never offset.
  s = draw(plan, Primitive::Lines, b);
  EXPECT_EQ(s.lines[0].offset, 0.0f);
}

TEST(PipelinePolygonOffset, NegativeSlopeUsesMagnitude) {
  raster::Vertex v[3];
  v[0].x = 0, v[0].y = 0, v[0].z = 0.5f;
  v[1].x = 10, v[1].y = 0, v[1].z = 0.5f;
  v[2].x = 0, v[2].y = 10, v[2].z = 0.3f;  // dz/dy = -0.02
  EXPECT_NEAR(polygonOffset(v, 3, 1.0f, 0.0f, 24), 0.02, 1e-7);
  v[2].z = 0.5f;
  EXPECT_NEAR(polygonOffset(v, 3, 1.0f, -1.0f, 24), -1.0 / 16777216.0, 1e-12);
}

TEST(PipelineAssembly, TexCoordsLandInTheirSlots) {
  VertexPlan plan = test::basicPlan();
  plan.texcoord.liveUnits = plan.texcoord.recordUnits = 0b0101;  // units 0 and 2 are sampled
  VertexBatch b = circle(3);
  b.texcoord[2] = {glm::vec4(1, 2, 3, 4), glm::vec4(0), glm::vec4(0)};
  const RecordingSink s = draw(plan, Primitive::Triangles, b);
  const auto& v = s.triangles[0].v[0].v;
  EXPECT_EQ(v[raster::kTexCoord0 + 8], 1.0f);
  EXPECT_EQ(v[raster::kTexCoord0 + 11], 4.0f);
  EXPECT_EQ(v[raster::kTexCoord0 + 3], 1.0f);  // unit 0 unset: q = 1
  EXPECT_EQ(v[raster::kTexCoord0 + 4], 0.0f);  // unit 1 is not live: never written
}

TEST(PipelineAssembly, ReusedPipelineGivesTheSameResult) {
  VertexPlan plan = test::basicPlan();
  Pipeline pipeline;
  RecordingSink a, c;
  pipeline.drawTo(plan, Primitive::Polygon, circle(9), a);
  pipeline.drawTo(plan, Primitive::Lines, circle(4), c);
  RecordingSink again;
  pipeline.drawTo(plan, Primitive::Polygon, circle(9), again);
  ASSERT_EQ(a.triangles.size(), again.triangles.size());
  for (std::size_t i = 0; i < a.triangles.size(); ++i)
    EXPECT_EQ(a.triangles[i].v[1].x, again.triangles[i].v[1].x);
}

}  // namespace
}  // namespace softgl::pipeline
