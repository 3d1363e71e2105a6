// Clipping in homogeneous coordinates: each view-volume plane, w = 0, user
// clip planes, huge and non-finite coordinates.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "pipeline/clipper.hpp"
#include "pipeline_test_support.hpp"

namespace softgl::pipeline {
namespace {

using test::addVertex;
using test::draw;
using test::RecordingSink;

void expectInsideViewport(const RecordingSink& s) {
  auto check = [](const raster::Vertex& v) {
    EXPECT_TRUE(std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z));
    EXPECT_GE(v.x, -1e-3f);
    EXPECT_LE(v.x, 100.001f);
    EXPECT_GE(v.y, -1e-3f);
    EXPECT_LE(v.y, 100.001f);
    EXPECT_GE(v.z, 0.0f);
    EXPECT_LE(v.z, 1.0f);
    EXPECT_GT(v.invW, 0.0f);
    EXPECT_TRUE(std::isfinite(v.invW));
  };
  for (const auto& t : s.triangles)
    for (const auto& v : t.v) check(v);
  for (const auto& l : s.lines)
    for (const auto& v : l.v) check(v);
  for (const auto& p : s.points) check(p.v);
}

TEST(PipelineClipping, InsideTriangleMapsThroughTheViewport) {
  VertexPlan plan = test::basicPlan();
  plan.viewportX = 10;
  plan.viewportY = 20;
  plan.depthNear = 0.25;
  plan.depthFar = 0.75;
  VertexBatch b;
  addVertex(b, glm::vec4(-1, -1, -1, 1));
  addVertex(b, glm::vec4(1, -1, 0, 1));
  addVertex(b, glm::vec4(0, 1, 1, 1));
  const RecordingSink s = draw(plan, Primitive::Triangles, b);
  ASSERT_EQ(s.triangles.size(), 1u);
  const auto& v = s.triangles[0].v;
  EXPECT_FLOAT_EQ(v[0].x, 10);
  EXPECT_FLOAT_EQ(v[0].y, 20);
  EXPECT_FLOAT_EQ(v[0].z, 0.25f);
  EXPECT_FLOAT_EQ(v[1].x, 110);
  EXPECT_FLOAT_EQ(v[1].z, 0.5f);
  EXPECT_FLOAT_EQ(v[2].x, 60);
  EXPECT_FLOAT_EQ(v[2].y, 120);
  EXPECT_FLOAT_EQ(v[2].z, 0.75f);
  EXPECT_FLOAT_EQ(v[0].invW, 1.0f);
}

TEST(PipelineClipping, PerspectiveDivideAndInvW) {
  VertexPlan plan = test::basicPlan();
  VertexBatch b;
  addVertex(b, glm::vec4(-2, -2, 0, 4));
  addVertex(b, glm::vec4(2, -2, 0, 4));
  addVertex(b, glm::vec4(0, 2, 0, 4));
  const RecordingSink s = draw(plan, Primitive::Triangles, b);
  ASSERT_EQ(s.triangles.size(), 1u);
  EXPECT_FLOAT_EQ(s.triangles[0].v[0].x, 25);
  EXPECT_FLOAT_EQ(s.triangles[0].v[2].y, 75);
  EXPECT_FLOAT_EQ(s.triangles[0].v[0].invW, 0.25f);
}

// A right triangle with its long legs along a plane's axis pokes out through
// that plane; the clipped area is known in closed form.
struct PlaneCase {
  int axis;    // 0 x, 1 y, 2 z
  float sign;  // which side
};

class PipelineClipPlane : public ::testing::TestWithParam<PlaneCase> {};

TEST_P(PipelineClipPlane, TriangleCrossingAPlaneIsCut) {
  const PlaneCase c = GetParam();
  VertexPlan plan = test::basicPlan();
  VertexBatch b;
  if (c.axis < 2) {
    // Triangle from the centre to 2 units out along the axis, 1 unit wide.
    glm::vec4 p0(0, 0, 0, 1), p1(0, 0, 0, 1), p2(0, 0, 0, 1);
    const int other = 1 - c.axis;
    p1[c.axis] = 2 * c.sign;
    p2[other] = 1;
    addVertex(b, p0, glm::vec4(0, 0, 0, 1));
    addVertex(b, p1, glm::vec4(1, 0, 0, 1));
    addVertex(b, p2, glm::vec4(0, 0, 0, 1));
    const RecordingSink s = draw(plan, Primitive::Triangles, b);
    // Kept: the part with |axis| <= 1, a trapezoid of NDC area 1*(1+0.5)/2.
    EXPECT_NEAR(s.totalArea(), 0.75 * 50 * 50, 1e-2);
    expectInsideViewport(s);
    // Red grows linearly along the axis: 0.5 on the plane.
    bool found = false;
    for (const auto& t : s.triangles)
      for (const auto& v : t.v) {
        const float coord = c.axis == 0 ? v.x : v.y;
        if (std::fabs(coord - (c.sign > 0 ? 100.0f : 0.0f)) < 1e-3f) {
          EXPECT_NEAR(v.v[raster::kColorR], 0.5f, 1e-5f);
          found = true;
        }
      }
    EXPECT_TRUE(found);
  } else {
    // A triangle spanning the whole viewport, tilted through the z plane.
    addVertex(b, glm::vec4(-1, -1, 0, 1));
    addVertex(b, glm::vec4(1, -1, 0, 1));
    addVertex(b, glm::vec4(-1, 1, 4 * c.sign, 1));
    const RecordingSink s = draw(plan, Primitive::Triangles, b);
    // z = 2 * sign * (y + 1) stays within [-1,1] for y <= -0.5, where the
    // triangle is x in [-1, -y]: area = integral of (1 - y) over [-1, -0.5].
    const double area = 0.875;
    EXPECT_NEAR(s.totalArea(), area * 50 * 50, 1e-2);
    expectInsideViewport(s);
  }
}

INSTANTIATE_TEST_SUITE_P(AllPlanes, PipelineClipPlane,
                         ::testing::Values(PlaneCase{0, -1}, PlaneCase{0, 1}, PlaneCase{1, -1},
                                           PlaneCase{1, 1}, PlaneCase{2, -1}, PlaneCase{2, 1}));

TEST(PipelineClipping, CrossingWZeroNeverReachesTheDivide) {
  VertexPlan plan = test::basicPlan();
  VertexBatch b;
  addVertex(b, glm::vec4(0, 0, 0, 1));
  addVertex(b, glm::vec4(0.5f, 0, 0, 1));
  addVertex(b, glm::vec4(0, 0.5f, 0, -1));  // behind the eye
  addVertex(b, glm::vec4(0, 0, 0, 0));      // w = 0 exactly
  addVertex(b, glm::vec4(0.5f, 0.5f, 0, 1));
  addVertex(b, glm::vec4(-0.5f, 0.5f, 0, 1));
  const RecordingSink s = draw(plan, Primitive::TriangleFan, b);
  expectInsideViewport(s);
  EXPECT_FALSE(s.triangles.empty());
}

TEST(PipelineClipping, AllOutsideDrawsNothing) {
  VertexPlan plan = test::basicPlan();
  VertexBatch b;
  addVertex(b, glm::vec4(2, 0, 0, 1));
  addVertex(b, glm::vec4(3, 0, 0, 1));
  addVertex(b, glm::vec4(2, 1, 0, 1));
  addVertex(b, glm::vec4(0, 0, 0, -1));  // every plane fails with w < 0
  addVertex(b, glm::vec4(0.1f, 0, 0, -1));
  addVertex(b, glm::vec4(0, 0.1f, 0, -1));
  const RecordingSink s = draw(plan, Primitive::Triangles, b);
  EXPECT_TRUE(s.triangles.empty());
}

class PipelineHugeCoordinates : public ::testing::TestWithParam<float> {};

TEST_P(PipelineHugeCoordinates, TriangleCoveringTheViewportClipsExactly) {
  const float big = GetParam();
  VertexPlan plan = test::basicPlan();
  VertexBatch b;
  addVertex(b, glm::vec4(-big, -big, 0, 1));
  addVertex(b, glm::vec4(big, -big, 0, 1));
  addVertex(b, glm::vec4(0, big, 0, 1));
  RecordingSink s = draw(plan, Primitive::Triangles, b);
  EXPECT_NEAR(s.totalArea(), 100.0 * 100.0, 1e-2);
  expectInsideViewport(s);
  // And a line through the viewport.
  VertexBatch l;
  addVertex(l, glm::vec4(-big, 0, 0, 1));
  addVertex(l, glm::vec4(big, 0, 0, 1));
  s = draw(plan, Primitive::Lines, l);
  ASSERT_EQ(s.lines.size(), 1u);
  EXPECT_NEAR(std::fabs(s.lines[0].v[1].x - s.lines[0].v[0].x), 100.0f, 1e-3f);
  expectInsideViewport(s);
}

INSTANTIATE_TEST_SUITE_P(Magnitudes, PipelineHugeCoordinates,
                         ::testing::Values(1e30f, 1e38f, 3e38f));

TEST(PipelineClipping, HugeCoordinatesThroughAProjection) {
  // A perspective projection multiplies 1e38 past the float range; the
  // double-precision clip coordinates keep it finite.
  VertexPlan plan = test::basicPlan();
  plan.projection = glm::mat4(4.0f);
  plan.projection[3][3] = 1.0f;
  VertexBatch b;
  addVertex(b, glm::vec4(-1e38f, -1e38f, 0, 1));
  addVertex(b, glm::vec4(1e38f, -1e38f, 0, 1));
  addVertex(b, glm::vec4(0, 1e38f, 0, 1));
  const RecordingSink s = draw(plan, Primitive::Triangles, b);
  EXPECT_NEAR(s.totalArea(), 100.0 * 100.0, 1e-2);
  expectInsideViewport(s);
}

TEST(PipelineClipping, NonFiniteVertexDropsOnlyItsPrimitives) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  VertexPlan plan = test::basicPlan();
  VertexBatch b;
  addVertex(b, -0.5f, -0.5f);
  addVertex(b, 0.5f, -0.5f);
  addVertex(b, -0.5f, 0.5f);
  addVertex(b, glm::vec4(nan, 0, 0, 1));
  addVertex(b, 0.5f, 0.5f);
  addVertex(b, 0.6f, 0.6f);
  addVertex(b, glm::vec4(0, inf, 0, 1));
  // Strip triangles: (0,1,2) ok, (1,2,3) (2,3,4) (3,4,5) use the NaN,
  // (4,5,6) uses the inf.
  RecordingSink s = draw(plan, Primitive::TriangleStrip, b);
  EXPECT_EQ(s.triangles.size(), 1u);
  s = draw(plan, Primitive::LineStrip, b);
  EXPECT_EQ(s.lines.size(), 6u - 3u);
  s = draw(plan, Primitive::Points, b);
  EXPECT_EQ(s.points.size(), 5u);
  expectInsideViewport(s);
}

TEST(PipelineClipping, NanWIsDropped) {
  VertexPlan plan = test::basicPlan();
  VertexBatch b;
  addVertex(b, glm::vec4(0, 0, 0, std::numeric_limits<float>::quiet_NaN()));
  addVertex(b, 0.5f, 0);
  addVertex(b, 0, 0.5f);
  const RecordingSink s = draw(plan, Primitive::Triangles, b);
  EXPECT_TRUE(s.triangles.empty());
}

TEST(PipelineClipping, UserClipPlaneInEyeCoordinates) {
  VertexPlan plan = test::basicPlan();
  plan.clipPlaneMask = 1u << 3;
  plan.clipPlanes[3] = glm::vec4(1, 0, 0, 0);  // keep eye x >= 0
  // The modelview shifts everything by +0.25 in x: the plane is in eye space.
  plan.modelview = glm::mat4(1.0f);
  plan.modelview[3][0] = 0.25f;
  VertexBatch b;
  addVertex(b, glm::vec4(-0.75f, -0.5f, 0, 1));
  addVertex(b, glm::vec4(0.25f, -0.5f, 0, 1));
  addVertex(b, glm::vec4(0.25f, 0.5f, 0, 1));
  addVertex(b, glm::vec4(-0.75f, 0.5f, 0, 1));
  const RecordingSink s = draw(plan, Primitive::Quads, b);
  // Eye-space quad x in [-0.5, 0.5]: half survives, window x >= 50.
  EXPECT_NEAR(s.totalArea(), 0.5 * 50 * 50, 1e-2);
  for (const auto& t : s.triangles)
    for (const auto& v : t.v) EXPECT_GE(v.x, 50.0f - 1e-4f);
  expectInsideViewport(s);
}

TEST(PipelineClipping, UserClipPlaneCullsPointsAndClipsLines) {
  VertexPlan plan = test::basicPlan();
  plan.clipPlaneMask = 1u;
  plan.clipPlanes[0] = glm::vec4(0, 1, 0, 0);  // y >= 0
  VertexBatch b;
  addVertex(b, glm::vec4(0, -0.5f, 0, 1), glm::vec4(0, 0, 0, 1));
  addVertex(b, glm::vec4(0, 0.5f, 0, 1), glm::vec4(1, 0, 0, 1));
  RecordingSink s = draw(plan, Primitive::Points, b);
  EXPECT_EQ(s.points.size(), 1u);
  s = draw(plan, Primitive::Lines, b);
  ASSERT_EQ(s.lines.size(), 1u);
  EXPECT_NEAR(s.lines[0].v[0].y, 50.0f, 1e-4f);
  EXPECT_NEAR(s.lines[0].v[0].v[raster::kColorR], 0.5f, 1e-5f);
  EXPECT_NEAR(s.lines[0].v[1].y, 75.0f, 1e-4f);
}

TEST(PipelineClipping, LinesClipAgainstTheViewVolume) {
  VertexPlan plan = test::basicPlan();
  VertexBatch b;
  addVertex(b, glm::vec4(-3, 0, 0, 1), glm::vec4(0, 0, 0, 1));
  addVertex(b, glm::vec4(3, 0, 0, 1), glm::vec4(1, 0, 0, 1));
  addVertex(b, glm::vec4(3, 1, 0, 1));
  addVertex(b, glm::vec4(4, 0, 0, 1));
  const RecordingSink s = draw(plan, Primitive::Lines, b);
  ASSERT_EQ(s.lines.size(), 1u);  // the second segment is outside
  EXPECT_NEAR(s.lines[0].v[0].x, 0.0f, 1e-4f);
  EXPECT_NEAR(s.lines[0].v[1].x, 100.0f, 1e-4f);
  EXPECT_NEAR(s.lines[0].v[0].v[raster::kColorR], 1.0f / 3.0f, 1e-5f);
  EXPECT_NEAR(s.lines[0].v[1].v[raster::kColorR], 2.0f / 3.0f, 1e-5f);
}

TEST(PipelineClipping, SharedEdgeIsCutAtIdenticalPoints) {
  // Two triangles sharing an edge that crosses x = w, each walking it in its
  // own direction: the new vertex on the shared edge must be bit-identical.
  VertexPlan plan = test::basicPlan();
  const glm::vec4 p0(0.3f, -0.7f, 0.1f, 1), p1(1.7f, 0.9f, -0.3f, 1.1f);
  const glm::vec4 p2(-0.2f, 0.8f, 0, 1), p3(1.9f, -0.8f, 0.2f, 0.9f);
  VertexBatch first, second;
  for (const auto& p : {p0, p1, p2}) addVertex(first, p);
  for (const auto& p : {p2, p1, p3}) addVertex(second, p);
  const RecordingSink s0 = draw(plan, Primitive::Triangles, first);
  const RecordingSink s1 = draw(plan, Primitive::Triangles, second);
  auto onPlane = [](const RecordingSink& s) {
    std::vector<std::pair<float, float>> pts;
    for (const auto& t : s.triangles)
      for (const auto& v : t.v)
        if (v.x == 100.0f) pts.emplace_back(v.x, v.y);
    return pts;
  };
  bool shared = false;
  for (const auto& p : onPlane(s0))
    for (const auto& q : onPlane(s1)) shared = shared || (p == q);
  EXPECT_TRUE(shared);
}

TEST(PipelineClipping, ClippedEdgeFlagsFollowMesa) {
  // Line mode: the edge a frustum plane creates is not drawn, one a user
  // clip plane creates is.
  VertexPlan plan = test::basicPlan();
  plan.polygonModeFront = plan.polygonModeBack = PolygonMode::Line;
  VertexBatch b;
  addVertex(b, glm::vec4(-0.5f, -0.5f, 0, 1));
  addVertex(b, glm::vec4(1.5f, -0.5f, 0, 1));
  addVertex(b, glm::vec4(-0.5f, 0.5f, 0, 1));
  RecordingSink s = draw(plan, Primitive::Triangles, b);
  EXPECT_EQ(s.lines.size(), 3u);  // 4 clipped vertices, the x = w edge hidden
  plan.clipPlaneMask = 1;
  plan.clipPlanes[0] = glm::vec4(-1, 0, 0, 0.75f);  // x <= 0.75
  s = draw(plan, Primitive::Triangles, b);
  EXPECT_EQ(s.lines.size(), 4u);
}

TEST(PipelineClipping, PolygonClipKeepsVertexOrder) {
  ClipVertex a{}, b{}, c{};
  a.clip = {-0.5, -0.5, 0, 1};
  b.clip = {2, -0.5, 0, 1};
  c.clip = {-0.5, 0.5, 0, 1};
  a.edge = b.edge = c.edge = true;
  std::vector<ClipVertex> poly{a, b, c}, scratch;
  clipPolygon(poly, scratch, 1u << 1);
  ASSERT_EQ(poly.size(), 4u);
  EXPECT_EQ(poly[0].clip.x, -0.5);
  EXPECT_EQ(poly[1].clip.x, 1.0);
  EXPECT_EQ(poly[2].clip.x, 1.0);
  EXPECT_FALSE(poly[1].edge);  // the new edge poly[1] -> poly[2] runs along the plane
  EXPECT_TRUE(poly[2].edge);   // the rest of the original edge b -> c
  EXPECT_EQ(poly[3].clip.x, -0.5);
}

}  // namespace
}  // namespace softgl::pipeline
