// Tiles and threads: the incremental row walk gives row()'s pixels, tile
// tests agree with the coverage, and binned drawing on several threads gives
// the bytes and fragment counts of drawing each primitive at once.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "raster/rasterizer.hpp"
#include "raster/tile_bins.hpp"
#include "raster/triangle_setup.hpp"
#include "raster_test_util.hpp"

namespace softgl::raster {
namespace {

using test::TestFramebuffer;
using test::vert;

TEST(RasterTiles, RowWalkMatchesClosedFormRows) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> pos(-40.0f, 140.0f);
  std::uniform_int_distribution<int> grid(-8, 108);
  const RectI clip{3, 2, 90, 95};
  int rows = 0;
  for (int n = 0; n < 3000; ++n) {
    // Every third triangle on the pixel-centre grid: horizontal edges, ties.
    auto p = [&] { return n % 3 == 0 ? static_cast<float>(grid(rng)) + 0.5f : pos(rng); };
    const Vertex a = vert(p(), p()), b = vert(p(), p()), c = vert(p(), p());
    TriangleCoverage cov;
    if (!cov.setup(a, b, c, clip)) continue;
    const int start = cov.yMin + n % 3;  // walks may start below the first row
    TriangleCoverage::RowWalk walk(cov, start);
    for (int y = start; y <= cov.yMax; ++y, walk.next()) {
      int x0 = 0, x1 = 0, w0 = 0, w1 = 0;
      const bool r = cov.row(y, x0, x1), w = walk.row(w0, w1);
      ASSERT_EQ(r, w) << "triangle " << n << " row " << y;
      if (r) {
        ASSERT_EQ(x0, w0) << "triangle " << n << " row " << y;
        ASSERT_EQ(x1, w1) << "triangle " << n << " row " << y;
        ++rows;
      }
    }
  }
  EXPECT_GT(rows, 10000);
}

TEST(RasterTiles, RectTestsAgreeWithCoverage) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> pos(-10.0f, 70.0f);
  std::uniform_int_distribution<int> corner(0, 59);
  const RectI clip{0, 0, 60, 60};
  int full = 0, missed = 0;
  for (int n = 0; n < 2000; ++n) {
    TriangleCoverage cov;
    if (!cov.setup(vert(pos(rng), pos(rng)), vert(pos(rng), pos(rng)), vert(pos(rng), pos(rng)),
                   clip))
      continue;
    int x0 = std::clamp(corner(rng), cov.xMin, cov.xMax),
        x1 = std::clamp(corner(rng), x0, cov.xMax);
    int y0 = std::clamp(corner(rng), cov.yMin, cov.yMax),
        y1 = std::clamp(corner(rng), y0, cov.yMax);
    int inside = 0;
    for (int y = y0; y <= y1; ++y) {
      int a = 0, b = 0;
      if (cov.row(y, a, b)) inside += std::max(0, std::min(b, x1) - std::max(a, x0) + 1);
    }
    const int area = (x1 - x0 + 1) * (y1 - y0 + 1);
    if (cov.coversRect(x0, y0, x1, y1)) {
      EXPECT_EQ(inside, area) << n;
      ++full;
    }
    if (cov.missesRect(x0, y0, x1, y1)) {
      EXPECT_EQ(inside, 0) << n;
      ++missed;
    }
  }
  EXPECT_GT(full, 50);
  EXPECT_GT(missed, 50);
}

// A scene through two state changes, with lines and points between the
// triangles, more triangles than one bin set holds.
uint64_t drawScene(Rasterizer& r, TestFramebuffer& t) {
  std::fill(t.fb.depth.values.begin(), t.fb.depth.values.end(), t.fb.depth.maxValue());
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> pos(-20.0f, 220.0f), small(-6.0f, 6.0f), unit(0, 1);
  FragmentPlan depthLess;
  depthLess.depthTest = true;
  depthLess.depthFunc = CompareFunc::Less;
  FragmentPlan blended = depthLess;
  blended.depthWrite = false;
  blended.ops.blend.enabled = true;
  blended.ops.blend.srcRGB = blended.ops.blend.srcAlpha = BlendFactor::SrcAlpha;
  blended.ops.blend.dstRGB = blended.ops.blend.dstAlpha = BlendFactor::OneMinusSrcAlpha;
  PrimitivePlan flat;
  flat.flatShade = true;
  auto v = [&](float x, float y) {
    return vert(x, y, unit(rng), unit(rng), unit(rng), unit(rng), unit(rng));
  };
  for (int pass = 0; pass < 3; ++pass) {
    r.begin(pass == 1 ? flat : PrimitivePlan{}, pass == 2 ? blended : depthLess, t.fb);
    for (int n = 0; n < 3000; ++n) {
      if (n % 10 == 0) {
        const float cx = pos(rng), cy = pos(rng);
        r.triangle(v(cx, cy), v(cx + 100 * small(rng), cy + 100 * small(rng)),
                   v(cx + 100 * small(rng), cy + 100 * small(rng)), 0);
      } else {
        const float cx = pos(rng), cy = pos(rng);
        r.triangle(v(cx, cy), v(cx + small(rng), cy + small(rng)),
                   v(cx + small(rng), cy + small(rng)), n % 7 == 0 ? 0.01f : 0.0f);
      }
      if (n == 1500) r.line(v(pos(rng), pos(rng)), v(pos(rng), pos(rng)), 0);
      if (n == 2000) r.point(v(pos(rng), pos(rng)), 0);
    }
  }
  return r.fragmentsWritten();
}

TEST(RasterTiles, BinnedDrawingMatchesDirectAtEveryThreadCount) {
  TestFramebuffer direct(200, 150, ColorFormat::RGBA8, 24);
  Rasterizer r1;
  const uint64_t n1 = drawScene(r1, direct);
  EXPECT_GT(n1, 100000u);
  for (int threads : {2, 3, 4}) {
    TestFramebuffer binned(200, 150, ColorFormat::RGBA8, 24);
    Rasterizer r;
    r.setThreads(threads);
    EXPECT_EQ(drawScene(r, binned), n1) << threads;
    EXPECT_EQ(binned.memory, direct.memory) << threads;
    EXPECT_EQ(binned.fb.depth.values, direct.fb.depth.values) << threads;
  }
}

TEST(RasterTiles, FlushMakesBinnedTrianglesVisible) {
  TestFramebuffer t(130, 70), ref(130, 70);
  Rasterizer r, direct;
  r.setThreads(2);
  r.begin(PrimitivePlan{}, FragmentPlan{}, t.fb);
  direct.begin(PrimitivePlan{}, FragmentPlan{}, ref.fb);
  r.triangle(vert(0, 0), vert(130, 0), vert(0, 70), 0);
  direct.triangle(vert(0, 0), vert(130, 0), vert(0, 70), 0);
  EXPECT_EQ(t.memory[0], 0);  // still in the bins
  r.flush();
  EXPECT_EQ(t.memory[0], 255);
  EXPECT_EQ(t.memory, ref.memory);
  EXPECT_EQ(r.fragmentsWritten(), direct.fragmentsWritten());
}

}  // namespace
}  // namespace softgl::raster
