// GL_POLYGON_SMOOTH: the coverage of pixel squares by a triangle (exact and
// separable) and the rasterizer's smooth triangles (alpha = coverage).
#include <gtest/gtest.h>

#include <cmath>

#include "raster/framebuffer_access.hpp"
#include "raster/polygon_coverage.hpp"
#include "raster/rasterizer.hpp"
#include "raster_test_util.hpp"

namespace softgl::raster {
namespace {

using test::TestFramebuffer;
using test::vert;

double coverageSum(const TriangleSquareCoverage& c, bool exact) {
  double sum = 0;
  for (int y = c.yMin; y <= c.yMax; ++y) {
    int x0 = 0, x1 = 0;
    if (!c.rowRange(y, x0, x1)) continue;
    for (int x = x0; x <= x1; ++x) sum += exact ? c.exact(x, y) : c.separable(x, y);
  }
  return sum;
}

TEST(PolygonCoverage, ExactAreasOfSquares) {
  TriangleSquareCoverage c;
  ASSERT_TRUE(c.setup({2, 4, 2}, {2, 2, 4}));  // legs of 2 along the axes
  EXPECT_DOUBLE_EQ(c.exact(2, 2), 1.0);
  EXPECT_DOUBLE_EQ(c.exact(3, 2), 0.5);  // cut along its diagonal
  EXPECT_DOUBLE_EQ(c.exact(2, 3), 0.5);
  EXPECT_DOUBLE_EQ(c.exact(3, 3), 0.0);
  EXPECT_DOUBLE_EQ(c.exact(1, 2), 0.0);
  EXPECT_NEAR(coverageSum(c, true), 2.0, 1e-12);
  // Clockwise gives the same coverage.
  TriangleSquareCoverage cw;
  ASSERT_TRUE(cw.setup({2, 2, 4}, {2, 4, 2}));
  EXPECT_DOUBLE_EQ(cw.exact(3, 2), 0.5);
}

TEST(PolygonCoverage, SumsToTheAreaAnywhere) {
  // A thin sliver and a large triangle far from the origin.
  const double far = 1 << 20;
  const std::array<std::array<double, 6>, 3> tris = {
      {{0.3, 7.9, 5.2, 0.1, 0.6, 6.3},
       {1.1, 9.7, 1.4, 1.2, 1.5, 1.3},
       {far + 0.25, far + 40.5, far + 3.75, far + 0.5, far + 2.25, far + 31.0}}};
  for (const auto& t : tris) {
    TriangleSquareCoverage c;
    ASSERT_TRUE(c.setup({t[0], t[1], t[2]}, {t[3], t[4], t[5]}));
    const double area =
        0.5 * std::fabs((t[1] - t[0]) * (t[5] - t[3]) - (t[4] - t[3]) * (t[2] - t[0]));
    EXPECT_NEAR(coverageSum(c, true), area, 1e-6 * std::max(1.0, area));
    // The separable estimate is fair on wide triangles; slivers thinner than
    // a pixel it overestimates (documented in polygon_coverage.hpp).
    if (area > 100) {
      EXPECT_NEAR(coverageSum(c, false), area, 0.05 * area);
    }
  }
}

TEST(PolygonCoverage, SeparableIsExactForAxisAlignedEdges) {
  TriangleSquareCoverage c;
  ASSERT_TRUE(c.setup({0, 20, 0}, {0.25, 0.25, 20}));  // bottom edge at y = 0.25
  EXPECT_DOUBLE_EQ(c.separable(5, 0), 0.75);
  EXPECT_DOUBLE_EQ(c.exact(5, 0), 0.75);
  EXPECT_FALSE(c.setup({0, 1, 2}, {0, 1, 2}));  // degenerate
}

TEST(RasterPolygonSmooth, AlphaIsTheCoverage) {
  TestFramebuffer t(8, 8);
  PrimitivePlan pp;
  pp.polygonSmooth = true;
  FragmentPlan fp;
  Rasterizer r;
  r.begin(pp, fp, t.fb);
  r.triangle(vert(2, 2), vert(6, 2), vert(2, 6), 0);  // hypotenuse through pixel diagonals
  EXPECT_EQ(readColor(t.fb, 2, 2)[3], 1.0f);
  EXPECT_EQ(readColor(t.fb, 5, 2)[3], std::round(0.5f * 255) / 255);
  EXPECT_EQ(readColor(t.fb, 5, 3)[3], 0.0f);  // outside the hypotenuse
  EXPECT_EQ(r.fragmentsWritten(), 10u);       // 6 full pixels and 4 halves
}

}  // namespace
}  // namespace softgl::raster
