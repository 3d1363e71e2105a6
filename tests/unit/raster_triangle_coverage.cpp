// Triangle coverage: closed meshes hit every pixel exactly once, the tie rule,
// bounding boxes, tiny and sliver triangles, hostile coordinates.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "raster/framebuffer_access.hpp"
#include "raster/rasterizer.hpp"
#include "raster/triangle_setup.hpp"
#include "raster_test_util.hpp"

namespace softgl::raster {
namespace {

using test::TestFramebuffer;
using test::vert;

struct Tri {
  Vertex a, b, c;
};

// Hits per pixel of a triangle list as the coverage code computes them.
std::vector<int> coverageCounts(const std::vector<Tri>& tris, int w, int h) {
  std::vector<int> hits(static_cast<std::size_t>(w * h), 0);
  const RectI clip{0, 0, w, h};
  for (const Tri& t : tris) {
    TriangleCoverage cov;
    if (!cov.setup(t.a, t.b, t.c, clip)) continue;
    for (int y = cov.yMin; y <= cov.yMax; ++y) {
      int x0 = 0, x1 = 0;
      if (!cov.row(y, x0, x1)) continue;
      for (int x = x0; x <= x1; ++x) ++hits[static_cast<std::size_t>(y * w + x)];
    }
  }
  return hits;
}

// Draws the list through the real rasterizer; returns fragments written and
// checks (by counting) that the written pixels are exactly the covered set.
uint64_t drawAll(const std::vector<Tri>& tris, TestFramebuffer& t) {
  Rasterizer r;
  r.begin(PrimitivePlan{}, FragmentPlan{}, t.fb);
  for (const Tri& tri : tris) r.triangle(tri.a, tri.b, tri.c, 0);
  return r.fragmentsWritten();
}

// A grid over [0,w]x[0,h] with jittered interior vertices, random diagonals
// and random winding; `quantum` snaps the jitter (0.5 puts many edges exactly
// through pixel centres).
std::vector<Tri> jitteredGrid(int w, int h, int n, float quantum, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> jit(-0.24f, 0.24f);  // keeps every quad convex
  std::vector<Vertex> pts(static_cast<std::size_t>((n + 1) * (n + 1)));
  const float cw = static_cast<float>(w) / static_cast<float>(n);
  const float ch = static_cast<float>(h) / static_cast<float>(n);
  auto snap = [&](float v) { return quantum > 0 ? std::round(v / quantum) * quantum : v; };
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      float x = static_cast<float>(i) * cw, y = static_cast<float>(j) * ch;
      if (i > 0 && i < n) x = snap(x + jit(rng) * cw);
      if (j > 0 && j < n) y = snap(y + jit(rng) * ch);
      pts[static_cast<std::size_t>(j * (n + 1) + i)] = vert(x, y);
    }
  std::vector<Tri> tris;
  auto P = [&](int i, int j) { return pts[static_cast<std::size_t>(j * (n + 1) + i)]; };
  auto add = [&](const Vertex& a, const Vertex& b, const Vertex& c) {
    if (rng() & 1u)
      tris.push_back({a, b, c});
    else
      tris.push_back({a, c, b});
  };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      if (rng() & 1u) {
        add(P(i, j), P(i + 1, j), P(i + 1, j + 1));
        add(P(i, j), P(i + 1, j + 1), P(i, j + 1));
      } else {
        add(P(i, j), P(i + 1, j), P(i, j + 1));
        add(P(i + 1, j), P(i + 1, j + 1), P(i, j + 1));
      }
    }
  return tris;
}

// A fan around a centre whose rim runs along the framebuffer border.
std::vector<Tri> borderFan(int w, int h, float cx, float cy, int perSide, bool flip) {
  std::vector<Vertex> rim;
  const float fw = static_cast<float>(w), fh = static_cast<float>(h);
  for (int i = 0; i < perSide; ++i) rim.push_back(vert(fw * static_cast<float>(i) / perSide, 0));
  for (int i = 0; i < perSide; ++i) rim.push_back(vert(fw, fh * static_cast<float>(i) / perSide));
  for (int i = 0; i < perSide; ++i)
    rim.push_back(vert(fw - fw * static_cast<float>(i) / perSide, fh));
  for (int i = 0; i < perSide; ++i)
    rim.push_back(vert(0, fh - fh * static_cast<float>(i) / perSide));
  std::vector<Tri> tris;
  const Vertex c = vert(cx, cy);
  for (std::size_t i = 0; i < rim.size(); ++i) {
    const Vertex& a = rim[i];
    const Vertex& b = rim[(i + 1) % rim.size()];
    tris.push_back(flip && (i % 2) ? Tri{c, b, a} : Tri{c, a, b});
  }
  return tris;
}

void expectExactlyOnce(const std::vector<Tri>& tris, int w, int h) {
  const std::vector<int> hits = coverageCounts(tris, w, h);
  int bad = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (hits[static_cast<std::size_t>(y * w + x)] != 1 && ++bad < 5)
        ADD_FAILURE() << "pixel " << x << "," << y << " hit "
                      << hits[static_cast<std::size_t>(y * w + x)] << " times";
  EXPECT_EQ(bad, 0);
  // The rasterizer proper: as many fragments as pixels, and none left blank.
  TestFramebuffer t(w, h);
  EXPECT_EQ(drawAll(tris, t), static_cast<uint64_t>(w * h));
  int blank = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) blank += readColor(t.fb, x, y)[0] == 0.0f;
  EXPECT_EQ(blank, 0);
}

TEST(RasterTriangle, JitteredGridHitsEveryPixelOnce) {
  for (unsigned seed = 1; seed <= 6; ++seed)
    expectExactlyOnce(jitteredGrid(64, 48, 9, 0, seed), 64, 48);
}

TEST(RasterTriangle, GridWithEdgesThroughPixelCentresHitsOnce) {
  for (unsigned seed = 10; seed <= 16; ++seed)
    expectExactlyOnce(jitteredGrid(40, 40, 8, 0.5f, seed), 40, 40);
  // Exact subpixel positions, and integer positions (edges through corners).
  expectExactlyOnce(jitteredGrid(40, 40, 8, 1.0f / 256, 3), 40, 40);
  expectExactlyOnce(jitteredGrid(40, 40, 8, 1.0f, 4), 40, 40);
}

TEST(RasterTriangle, FanHitsEveryPixelOnceBothWindings) {
  expectExactlyOnce(borderFan(50, 30, 20.5f, 10.5f, 7, false), 50, 30);
  expectExactlyOnce(borderFan(50, 30, 20.5f, 10.5f, 7, true), 50, 30);
  expectExactlyOnce(borderFan(32, 32, 16.0f, 16.0f, 8, true), 32, 32);
  expectExactlyOnce(borderFan(33, 17, 3.3f, 15.9f, 5, true), 33, 17);
}

TEST(RasterTriangle, TieRuleOnHorizontalAndVerticalEdges) {
  // Two triangles sharing the diagonal and the square's edges through pixel
  // centres: rows and columns on the left and bottom edges are owned (GL
  // window space, y up, as llvmpipe), those on the top and right are not.
  const std::vector<Tri> lower{{vert(1.5f, 1.5f), vert(9.5f, 1.5f), vert(1.5f, 9.5f)}};
  const std::vector<int> h = coverageCounts(lower, 12, 12);
  EXPECT_EQ(h[1 * 12 + 1], 1);  // corner on left and bottom edges
  EXPECT_EQ(h[1 * 12 + 8], 1);  // bottom edge
  EXPECT_EQ(h[1 * 12 + 9], 0);  // bottom-right vertex
  EXPECT_EQ(h[8 * 12 + 1], 1);  // left edge
  EXPECT_EQ(h[9 * 12 + 1], 0);  // top vertex
  const std::vector<Tri> upper{{vert(9.5f, 9.5f), vert(1.5f, 9.5f), vert(9.5f, 1.5f)}};
  const std::vector<int> u = coverageCounts(upper, 12, 12);
  EXPECT_EQ(u[9 * 12 + 5], 0);  // top edge not owned
  EXPECT_EQ(u[5 * 12 + 9], 0);  // right edge not owned
  EXPECT_EQ(u[8 * 12 + 8], 1);
  // The shared diagonal: each centre on it belongs to exactly one of the two.
  for (int i = 2; i < 9; ++i) {
    const int x = i, y = 10 - i;  // centre (x+.5, y+.5) with x + y = 10 lies on the diagonal
    EXPECT_EQ(h[y * 12 + x] + u[y * 12 + x], 1) << x << "," << y;
  }
  // Reversing the windings does not change ownership.
  const std::vector<Tri> lowerCw{{vert(1.5f, 1.5f), vert(1.5f, 9.5f), vert(9.5f, 1.5f)}};
  EXPECT_EQ(coverageCounts(lowerCw, 12, 12), h);
}

TEST(RasterTriangle, NothingOutsideTheBoundingBox) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> pos(-5.0f, 37.0f);
  for (int n = 0; n < 300; ++n) {
    const Vertex a = vert(pos(rng), pos(rng)), b = vert(pos(rng), pos(rng)),
                 c = vert(pos(rng), pos(rng));
    TestFramebuffer t(32, 32);
    Rasterizer r;
    r.begin(PrimitivePlan{}, FragmentPlan{}, t.fb);
    r.triangle(a, b, c, 0);
    const float x0 = std::min({a.x, b.x, c.x}), x1 = std::max({a.x, b.x, c.x});
    const float y0 = std::min({a.y, b.y, c.y}), y1 = std::max({a.y, b.y, c.y});
    uint64_t count = 0;
    for (int y = 0; y < 32; ++y)
      for (int x = 0; x < 32; ++x) {
        if (readColor(t.fb, x, y)[0] == 0.0f) continue;
        ++count;
        const float cx = static_cast<float>(x) + 0.5f, cy = static_cast<float>(y) + 0.5f;
        // Centres covered lie within the snapped box: 1/512 of slack.
        EXPECT_TRUE(cx >= x0 - 0.002f && cx <= x1 + 0.002f && cy >= y0 - 0.002f &&
                    cy <= y1 + 0.002f)
            << "pixel " << x << "," << y;
      }
    EXPECT_EQ(count, r.fragmentsWritten());
  }
}

TEST(RasterTriangle, SubpixelAndSliverTriangles) {
  TestFramebuffer t(16, 16);
  Rasterizer r;
  r.begin(PrimitivePlan{}, FragmentPlan{}, t.fb);
  // Tiny triangle around a centre: exactly that pixel.
  r.triangle(vert(4.4f, 4.4f), vert(4.7f, 4.4f), vert(4.5f, 4.7f), 0);
  EXPECT_EQ(r.fragmentsWritten(), 1u);
  EXPECT_NE(readColor(t.fb, 4, 4)[0], 0.0f);
  // Tiny triangle between centres: nothing.
  r.triangle(vert(6.6f, 6.6f), vert(6.9f, 6.6f), vert(6.7f, 6.9f), 0);
  EXPECT_EQ(r.fragmentsWritten(), 1u);
  // Below the subpixel grid: degenerate after snapping.
  r.triangle(vert(8.5f, 8.5f), vert(8.5001f, 8.5f), vert(8.5f, 8.5001f), 0);
  EXPECT_EQ(r.fragmentsWritten(), 1u);
  // A long sliver along a row of centres owns every centre of its bottom edge.
  r.triangle(vert(0.5f, 10.5f), vert(15.9f, 10.5f), vert(0.5f, 10.51f), 0);
  EXPECT_EQ(r.fragmentsWritten(), 1u + 16u);
  // Degenerate (collinear) triangle: nothing.
  r.triangle(vert(1, 1), vert(5, 5), vert(9, 9), 0);
  EXPECT_EQ(r.fragmentsWritten(), 17u);
}

TEST(RasterTriangle, HostileCoordinatesNeverCrashOrHang) {
  TestFramebuffer t(64, 64, ColorFormat::RGBA8, 24);
  Rasterizer r;
  FragmentPlan fp;
  fp.depthTest = true;
  fp.depthFunc = CompareFunc::Always;
  r.begin(PrimitivePlan{}, fp, t.fb);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  const float vals[] = {nan, inf, -inf, 1e38f, -1e38f, 3e6f, -3e6f, 2097152.0f, -2097152.0f};
  for (float v : vals) {
    r.triangle(vert(v, 10), vert(20, 10), vert(10, 20), 0);
    r.triangle(vert(10, 10), vert(v, v), vert(10, 20), 0);
    r.line(vert(v, 10), vert(20, 10), 0);
    r.line(vert(v, v), vert(20, 30), 0);
    r.point(vert(v, 10), 0);
    Vertex z = vert(5, 5);
    z.z = v;
    r.triangle(z, vert(20, 5), vert(5, 20), 0);
    Vertex w = vert(5, 5);
    w.invW = v;
    r.triangle(w, vert(20, 5), vert(5, 20), 0);
    w.v[kColorR] = v;
    r.triangle(vert(30, 30), w, vert(40, 50), v);
  }
  // A triangle reaching the guard band still covers the framebuffer rows.
  const uint64_t before = r.fragmentsWritten();
  r.triangle(vert(-2000000, -2000000), vert(2000000, -2000000), vert(0, 2000000), 0);
  EXPECT_EQ(r.fragmentsWritten() - before, 64u * 64u);
  // Beyond the guard band the triangle is clipped in window space, not dropped.
  for (float far : {3e6f, 1e9f, 1e30f, 3e38f}) {
    TestFramebuffer f(64, 64);
    Rasterizer g;
    g.begin(PrimitivePlan{}, FragmentPlan{}, f.fb);
    g.triangle(vert(0, 0), vert(far, 0), vert(0, 64), 0);  // up to y = 64 - 64x/far
    EXPECT_EQ(g.fragmentsWritten(), 64u * 64u) << far;
    g.triangle(vert(-far, -far), vert(far, -far), vert(0, far), 0);  // covers all again
    EXPECT_EQ(g.fragmentsWritten(), 2u * 64u * 64u) << far;
  }
}

TEST(RasterTriangle, GuardBandClipKeepsSharedEdgesWatertight) {
  // Two triangles sharing an edge that leaves the guard band: no gap, no overlap.
  const float far = 1e12f;
  const std::vector<Tri> tris{{vert(-far, 10.25f), vert(far, 20.75f), vert(0, 64)},
                              {vert(far, 20.75f), vert(-far, 10.25f), vert(0, 0)}};
  TestFramebuffer t(64, 64);
  EXPECT_EQ(drawAll(tris, t), 64u * 64u);
}

}  // namespace
}  // namespace softgl::raster
