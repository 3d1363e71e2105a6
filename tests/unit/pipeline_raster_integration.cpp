// The pipeline feeding the real rasterizer: clipped meshes must still hit
// every covered pixel exactly once (clipping must not open cracks or overlap
// along the new edges).
#include <cmath>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "pipeline_test_support.hpp"
#include "raster_test_util.hpp"

namespace softgl::pipeline {
namespace {

constexpr int kW = 64, kH = 48;

struct Scene {
  raster::test::TestFramebuffer target{kW, kH, raster::ColorFormat::RGBA32F};
  raster::Rasterizer rast;
  Pipeline pipeline;
  VertexPlan plan = test::basicPlan();
  Scene() {
    plan.viewportW = kW;
    plan.viewportH = kH;
    rast.begin(raster::PrimitivePlan{}, raster::FragmentPlan{}, target.fb);
  }
  uint64_t coveredPixels() const {
    const auto* px = reinterpret_cast<const float*>(target.memory.data());
    uint64_t n = 0;
    for (int i = 0; i < kW * kH; ++i) n += px[4 * i + 3] != 0.0f;
    return n;
  }
};

// A grid of quads as one triangle strip per row, in object coordinates.
void drawGrid(Scene& s, int n, float extent, glm::mat4 modelview) {
  s.plan.modelview = modelview;
  for (int row = 0; row < n; ++row) {
    VertexBatch b;
    for (int col = 0; col <= n; ++col) {
      for (int k = 0; k < 2; ++k) {
        const float x = -extent + 2 * extent * float(col) / float(n);
        const float y = -extent + 2 * extent * float(row + 1 - k) / float(n);
        test::addVertex(b, glm::vec4(x, y, 0, 1));
      }
    }
    s.pipeline.draw(s.plan, Primitive::TriangleStrip, b, s.rast);
  }
}

TEST(PipelineRasterIntegration, TiltedPlaneThroughNearAndFarIsWatertight) {
  Scene s;
  s.plan.projection = glm::frustum(-1.0f, 1.0f, -0.75f, 0.75f, 1.0f, 10.0f);
  glm::mat4 mv = glm::translate(glm::mat4(1.0f), glm::vec3(0.3f, -0.2f, -5.0f));
  mv = glm::rotate(mv, glm::radians(63.0f), glm::vec3(1, 0.2f, 0));
  drawGrid(s, 13, 14.0f, mv);
  const uint64_t covered = s.coveredPixels();
  EXPECT_GT(covered, uint64_t(kW * kH / 4));
  EXPECT_LT(covered, uint64_t(kW * kH));  // the far plane cuts part away
  EXPECT_EQ(s.rast.fragmentsWritten(), covered);
}

TEST(PipelineRasterIntegration, HugeQuadCoversTheViewportOnce) {
  Scene s;
  s.plan.viewportX = 5;  // a viewport inside the window: nothing outside it
  s.plan.viewportY = 3;
  s.plan.viewportW = 40;
  s.plan.viewportH = 30;
  VertexBatch b;
  test::addVertex(b, glm::vec4(-1e38f, -1e38f, 0, 1));
  test::addVertex(b, glm::vec4(1e38f, -1e38f, 0, 1));
  test::addVertex(b, glm::vec4(1e38f, 1e38f, 0, 1));
  test::addVertex(b, glm::vec4(-1e38f, 1e38f, 0, 1));
  s.pipeline.draw(s.plan, Primitive::Quads, b, s.rast);
  EXPECT_EQ(s.coveredPixels(), uint64_t(40 * 30));
  EXPECT_EQ(s.rast.fragmentsWritten(), uint64_t(40 * 30));
}

}  // namespace
}  // namespace softgl::pipeline
