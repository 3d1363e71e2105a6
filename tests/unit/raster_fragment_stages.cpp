// Fragment stages and interpolation: depth functions and mask, colour mask,
// polygon stipple, flat/smooth/perspective varyings, z with offset.
#include <gtest/gtest.h>

#include <cmath>

#include "raster/framebuffer_access.hpp"
#include "raster/rasterizer.hpp"
#include "raster_test_util.hpp"

namespace softgl::raster {
namespace {

using test::TestFramebuffer;
using test::vert;

// A right triangle covering the lower-left half of a 16x16 buffer, with z.
void drawHalf(Rasterizer& r, float z) {
  r.triangle(vert(0, 0, z), vert(16, 0, z), vert(0, 16, z), 0);
}

TEST(RasterDepth, AllEightFunctions) {
  struct Case {
    CompareFunc f;
    bool less, equal, greater;  // does a fragment pass when it is < / == / > stored
  };
  const Case cases[] = {
      {CompareFunc::Never, false, false, false},  {CompareFunc::Less, true, false, false},
      {CompareFunc::Equal, false, true, false},   {CompareFunc::LEqual, true, true, false},
      {CompareFunc::Greater, false, false, true}, {CompareFunc::NotEqual, true, false, true},
      {CompareFunc::GEqual, false, true, true},   {CompareFunc::Always, true, true, true}};
  for (int bits : {16, 24, 32}) {
    for (const Case& c : cases) {
      const float zs[3] = {0.25f, 0.5f, 0.75f};
      const bool expect[3] = {c.less, c.equal, c.greater};
      for (int k = 0; k < 3; ++k) {
        TestFramebuffer t(16, 16, ColorFormat::RGBA8, bits);
        ClearRequest cr;
        cr.depth = true;
        cr.depthValue = 0.5;
        clear(t.fb, cr);
        FragmentPlan fp;
        fp.depthTest = true;
        fp.depthFunc = c.f;
        Rasterizer r;
        r.begin(PrimitivePlan{}, fp, t.fb);
        drawHalf(r, zs[k]);
        EXPECT_EQ(r.fragmentsWritten() > 0, expect[k])
            << bits << " func " << int(c.f) << " k " << k;
        EXPECT_EQ(readColor(t.fb, 3, 3)[0] > 0, expect[k]);
        const float want = expect[k] ? zs[k] : 0.5f;
        EXPECT_NEAR(readDepth(t.fb, 3, 3), want, 1e-4);
        EXPECT_NEAR(readDepth(t.fb, 15, 15), 0.5f, 1e-4);  // not covered
      }
    }
  }
}

TEST(RasterDepth, MaskOffsetClampAndNoDepthBuffer) {
  TestFramebuffer t(16, 16, ColorFormat::RGBA8, 24);
  ClearRequest cr;
  cr.depth = true;
  cr.depthValue = 1.0;
  clear(t.fb, cr);
  FragmentPlan fp;
  fp.depthTest = true;
  fp.depthWrite = false;
  Rasterizer r;
  r.begin(PrimitivePlan{}, fp, t.fb);
  drawHalf(r, 0.5f);
  EXPECT_GT(r.fragmentsWritten(), 0u);
  EXPECT_EQ(readDepthRaw(t.fb, 2, 2), t.fb.depth.maxValue());  // glDepthMask(GL_FALSE)
  fp.depthWrite = true;
  r.begin(PrimitivePlan{}, fp, t.fb);
  r.triangle(vert(0, 0, 0.5f), vert(32, 0, 0.5f), vert(0, 32, 0.5f), 0.125f);
  EXPECT_EQ(readDepthRaw(t.fb, 2, 2), quantizeDepth(0.625, t.fb.depth.maxValue()));
  r.triangle(vert(0, 0, 0.5f), vert(32, 0, 0.5f), vert(0, 32, 0.5f), -2.0f);
  EXPECT_EQ(readDepthRaw(t.fb, 2, 2), 0u);  // clamped to 0
  // Interpolated linearly in window space: z = x/16 along the bottom row.
  fp.depthFunc = CompareFunc::Always;
  r.begin(PrimitivePlan{}, fp, t.fb);
  r.triangle(vert(0, 0, 0), vert(16, 0, 1), vert(0, 16, 0), 0);
  EXPECT_NEAR(readDepth(t.fb, 7, 0), 7.5f / 16, 1e-6);
  // No depth buffer: the test always passes (GL 1.5 §4.1.5).
  TestFramebuffer nd(16, 16);
  fp.depthFunc = CompareFunc::Never;
  r.begin(PrimitivePlan{}, fp, nd.fb);
  drawHalf(r, 0.5f);
  EXPECT_GT(r.fragmentsWritten(), 0u);
}

TEST(RasterColorMask, ChannelsKeepTheirOldValues) {
  TestFramebuffer t(8, 8, ColorFormat::RGBA8, 0, true, 0, 0x11);
  FragmentPlan fp;
  fp.colorMask = {true, false, true, false};
  Rasterizer r;
  r.begin(PrimitivePlan{}, fp, t.fb);
  r.triangle(vert(0, 0), vert(16, 0), vert(0, 16), 0);
  EXPECT_EQ(t.memory[0], 0xFF);
  EXPECT_EQ(t.memory[1], 0x11);
  EXPECT_EQ(t.memory[2], 0xFF);
  EXPECT_EQ(t.memory[3], 0x11);
  // All channels off: nothing written, but fragments count and depth is written.
  TestFramebuffer d(8, 8, ColorFormat::RGB565, 16, true, 0, 0x22);
  fp.colorMask = {false, false, false, false};
  fp.depthTest = true;
  fp.depthFunc = CompareFunc::Always;
  r.begin(PrimitivePlan{}, fp, d.fb);
  const uint64_t before = r.fragmentsWritten();
  r.triangle(vert(0, 0, 0.25f), vert(16, 0, 0.25f), vert(0, 16, 0.25f), 0);
  EXPECT_GT(r.fragmentsWritten(), before);
  EXPECT_EQ(d.memory[0], 0x22);
  EXPECT_NEAR(readDepth(d.fb, 0, 0), 0.25f, 1e-4);
  // 565 with green masked: red and blue change, green bits stay.
  TestFramebuffer g(4, 4, ColorFormat::RGB565, 0, true, 0, 0);
  fp = FragmentPlan{};
  fp.colorMask = {true, false, true, true};
  r.begin(PrimitivePlan{}, fp, g.fb);
  r.point(vert(0.5f, 0.5f), 0);
  EXPECT_EQ(g.memory[0] | (g.memory[1] << 8), 0xF81F);
}

TEST(RasterStipple, PolygonStippleBitConvention) {
  PrimitivePlan pp;
  pp.polygonStipple = true;
  for (int y = 0; y < 32; ++y)  // bit 31 is x = 0: a checkerboard shifted per row
    pp.polygonStipplePattern[static_cast<std::size_t>(y)] = (y & 1) ? 0x55555555u : 0xAAAAAAAAu;
  pp.polygonStipplePattern[3] = 0x80000001u;  // x = 0 and x = 31 on row 3
  TestFramebuffer t(40, 40);
  Rasterizer r;
  r.begin(pp, FragmentPlan{}, t.fb);
  r.triangle(vert(0, 0), vert(80, 0), vert(0, 80), 0);
  for (int y = 0; y < 40; ++y)
    for (int x = 0; x < 40; ++x) {
      bool on = ((x + y) & 1) == 0;
      if ((y & 31) == 3) on = (x & 31) == 0 || (x & 31) == 31;
      EXPECT_EQ(readColor(t.fb, x, y)[0] > 0, on) << x << "," << y;
    }
  // Lines and points ignore the polygon stipple.
  TestFramebuffer l(8, 8);
  pp.polygonStipplePattern.fill(0);
  r.begin(pp, FragmentPlan{}, l.fb);
  const uint64_t before = r.fragmentsWritten();
  r.line(vert(0, 0.5f), vert(8, 0.5f), 0);
  r.point(vert(3.5f, 5.5f), 0);
  EXPECT_EQ(r.fragmentsWritten() - before, 9u);
}

TEST(RasterInterpolation, SmoothFlatAndPerspective) {
  TestFramebuffer t(16, 16, ColorFormat::RGBA32F);
  t.fb.color.clampFloat = false;
  PrimitivePlan pp;
  pp.perspective = false;
  Rasterizer r;
  r.begin(pp, FragmentPlan{}, t.fb);
  // Red = x/16 linearly.
  r.triangle(vert(0, 0, 0.5f, 0), vert(16, 0, 0.5f, 1), vert(0, 16, 0.5f, 0), 0);
  EXPECT_NEAR(readColor(t.fb, 3, 1)[0], 3.5f / 16, 1e-5);
  // Flat: every fragment takes the first vertex's varyings.
  pp.flatShade = true;
  r.begin(pp, FragmentPlan{}, t.fb);
  r.triangle(vert(16, 16, 0.5f, 0.25f, 0.5f, 0.75f), vert(0, 16, 0.5f, 1), vert(16, 0, 0.5f, 0), 0);
  EXPECT_FLOAT_EQ(readColor(t.fb, 14, 14)[1], 0.5f);
  EXPECT_FLOAT_EQ(readColor(t.fb, 10, 12)[2], 0.75f);
  // Perspective: along the bottom edge from w=1 (red 0) to w=4 (red 1), the
  // screen-space midpoint has red = (0.5*0 + 0.5*1/4) / (0.5 + 0.5/4) = 0.2.
  pp.flatShade = false;
  pp.perspective = true;
  r.begin(pp, FragmentPlan{}, t.fb);
  Vertex a = vert(0, 0, 0.5f, 0), b = vert(16, 0, 0.5f, 1), c = vert(0, 16, 0.5f, 0);
  a.invW = 1;
  b.invW = 0.25f;
  c.invW = 1;
  r.triangle(a, b, c, 0);
  const float s = 8.0f / 16;  // pixel (7,0) centre 7.5, plus y 0.5: barycentric of b = 7.5/16
  (void)s;
  const float lb = 7.5f / 16, la = 1 - lb - 0.5f / 16, lc = 0.5f / 16;
  const float want = (lb * 0.25f) / (la + lb * 0.25f + lc);
  EXPECT_NEAR(readColor(t.fb, 7, 0)[0], want, 1e-5);
}

}  // namespace
}  // namespace softgl::raster
