// The vertex stages four at a time: batches of every length (whole lane
// groups and tails), float clip coordinates with the double fallback, and the
// double-precision path (VertexPrecision::Double) against the float one.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "pipeline_test_support.hpp"

namespace softgl::pipeline {
namespace {

VertexPlan perspectivePlan() {
  VertexPlan p = test::basicPlan();
  p.projection = glm::frustum(-1.0f, 1.0f, -1.0f, 1.0f, 1.0f, 10.0f);
  p.modelview = glm::rotate(glm::translate(glm::mat4(1.0f), glm::vec3(0.1f, -0.2f, -3.0f)), 0.3f,
                            glm::vec3(0.2f, 1.0f, 0.1f));
  return p;
}

// Triangles fanned around the origin, some of them crossing the view volume.
VertexBatch fanBatch(int triangles) {
  VertexBatch b;
  for (int t = 0; t < triangles; ++t) {
    const float a = 0.37f * float(t);
    const float r = 0.5f + 0.4f * float(t % 5);
    test::addVertex(b, glm::vec4(0, 0, 0, 1), glm::vec4(1, 0, 0, 1));
    test::addVertex(b, glm::vec4(r * std::cos(a), r * std::sin(a), 0.2f, 1), glm::vec4(0, 1, 0, 1));
    test::addVertex(b, glm::vec4(r * std::cos(a + 0.3f), r * std::sin(a + 0.3f), -0.1f, 1),
                    glm::vec4(0, 0, 1, 1));
  }
  return b;
}

TEST(PipelinePrecision, EveryBatchLengthGivesTheSameTriangles) {
  const VertexPlan plan = perspectivePlan();
  const VertexBatch all = fanBatch(9);
  const test::RecordingSink whole = test::draw(plan, Primitive::Triangles, all);
  ASSERT_GT(whole.triangles.size(), 5u);
  // Each triangle drawn alone (3 vertices: one lane group with a tail) is
  // bit-identical to the same triangle inside the long batch.
  std::size_t k = 0;
  for (int t = 0; t < 9; ++t) {
    const VertexBatch one = fanBatch(t + 1);
    VertexBatch last;
    for (int v = 0; v < 3; ++v)
      test::addVertex(last, one.position[std::size_t(3 * t + v)],
                      one.color[std::size_t(3 * t + v)]);
    const test::RecordingSink s = test::draw(plan, Primitive::Triangles, last);
    for (const auto& tri : s.triangles) {
      ASSERT_LT(k, whole.triangles.size());
      for (int v = 0; v < 3; ++v) {
        EXPECT_EQ(tri.v[v].x, whole.triangles[k].v[v].x);
        EXPECT_EQ(tri.v[v].y, whole.triangles[k].v[v].y);
        EXPECT_EQ(tri.v[v].z, whole.triangles[k].v[v].z);
        EXPECT_EQ(tri.v[v].invW, whole.triangles[k].v[v].invW);
      }
      ++k;
    }
  }
  EXPECT_EQ(k, whole.triangles.size());
}

TEST(PipelinePrecision, DoubleAgreesWithFloat) {
  VertexPlan plan = perspectivePlan();
  const VertexBatch b = fanBatch(9);
  const test::RecordingSink f = test::draw(plan, Primitive::Triangles, b);
  plan.precision = VertexPrecision::Double;
  const test::RecordingSink d = test::draw(plan, Primitive::Triangles, b);
  ASSERT_EQ(f.triangles.size(), d.triangles.size());
  for (std::size_t t = 0; t < f.triangles.size(); ++t) {
    for (int v = 0; v < 3; ++v) {
      EXPECT_NEAR(f.triangles[t].v[v].x, d.triangles[t].v[v].x, 1e-3f);
      EXPECT_NEAR(f.triangles[t].v[v].y, d.triangles[t].v[v].y, 1e-3f);
      EXPECT_NEAR(f.triangles[t].v[v].z, d.triangles[t].v[v].z, 1e-5f);
    }
  }
}

TEST(PipelinePrecision, FloatOverflowFallsBackToDouble) {
  // Clip coordinates of +-6e38 overflow float but not double: each triangle
  // is clipped to the whole viewport instead of being dropped.
  VertexPlan plan = test::basicPlan();
  plan.modelview = glm::scale(glm::mat4(1.0f), glm::vec3(2.0f));
  VertexBatch b;
  for (int i = 0; i < 5; ++i) {  // a lane group and a tail
    test::addVertex(b, glm::vec4(-3e38f, -3e38f, 0, 1));
    test::addVertex(b, glm::vec4(3e38f, -3e38f, 0, 1));
    test::addVertex(b, glm::vec4(0, 3e38f, 0, 1));
  }
  const test::RecordingSink s = test::draw(plan, Primitive::Triangles, b);
  EXPECT_NEAR(s.totalArea(), 5 * 100.0 * 100.0, 1.0);
}

}  // namespace
}  // namespace softgl::pipeline
