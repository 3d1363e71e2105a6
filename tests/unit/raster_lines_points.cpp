// Lines (diamond exit, wide, stipple, interpolation) and points. The expected
// pixel sets were taken from Mesa llvmpipe drawing the same segments.
#include <gtest/gtest.h>

#include <set>
#include <utility>
#include <vector>

#include "raster/framebuffer_access.hpp"
#include "raster/rasterizer.hpp"
#include "raster_test_util.hpp"

namespace softgl::raster {
namespace {

using test::TestFramebuffer;
using test::vert;
using Pixels = std::set<std::pair<int, int>>;

Pixels covered(const TestFramebuffer& t) {
  Pixels p;
  for (int y = 0; y < t.fb.height(); ++y)
    for (int x = 0; x < t.fb.width(); ++x)
      if (readColor(t.fb, x, y)[0] > 0) p.insert({x, y});
  return p;
}

Pixels drawLine(float x0, float y0, float x1, float y1, float width) {
  TestFramebuffer t(20, 20);
  PrimitivePlan pp;
  pp.lineWidth = width;
  Rasterizer r;
  r.begin(pp, FragmentPlan{}, t.fb);
  r.line(vert(x0, y0), vert(x1, y1), 0);
  return covered(t);
}

Pixels run(int x0, int x1, int y) {
  Pixels p;
  for (int x = x0; x <= x1; ++x) p.insert({x, y});
  return p;
}

TEST(RasterLine, DiamondExitMatchesLlvmpipe) {
  // Integer endpoints: the centre line lies between rows; the lower one wins.
  EXPECT_EQ(drawLine(2, 2, 12, 2, 1), run(2, 11, 1));
  EXPECT_EQ(drawLine(12, 2, 2, 2, 1), run(2, 11, 1));
  EXPECT_EQ(drawLine(2.5f, 2.5f, 12.5f, 2.5f, 1), run(2, 11, 2));
  const Pixels slope = {{10, 6}, {11, 6}, {8, 5}, {9, 5}, {6, 4},
                        {7, 4},  {4, 3},  {5, 3}, {2, 2}, {3, 2}};
  EXPECT_EQ(drawLine(2, 2, 12, 7, 1), slope);
  EXPECT_EQ(drawLine(12, 7, 2, 2, 1), slope);
  const Pixels ymajor = {{6, 11}, {6, 10}, {5, 9}, {5, 8}, {4, 7},
                         {4, 6},  {3, 5},  {3, 4}, {2, 3}, {2, 2}};
  EXPECT_EQ(drawLine(2, 2, 7, 12, 1), ymajor);
  // Start inside a diamond behind its centre: that pixel is produced; the
  // reversed segment ends in it, so it is not.
  const Pixels fwd = {{14, 9}, {12, 8}, {13, 8}, {11, 7}, {9, 6}, {10, 6}, {7, 5},
                      {8, 5},  {5, 4},  {6, 4},  {3, 3},  {4, 3}, {2, 2}};
  EXPECT_EQ(drawLine(2.3f, 2.7f, 14.6f, 9.1f, 1), fwd);
  Pixels back = fwd;
  back.erase({2, 2});
  EXPECT_EQ(drawLine(14.6f, 9.1f, 2.3f, 2.7f, 1), back);
  // Short segments: one that stays inside a diamond produces nothing.
  EXPECT_TRUE(drawLine(5.5f, 5.5f, 5.7f, 5.6f, 1).empty());
  EXPECT_EQ(drawLine(5.2f, 5.5f, 5.9f, 5.6f, 1), (Pixels{{5, 5}}));
  EXPECT_EQ(drawLine(5.5f, 5.5f, 6.5f, 5.5f, 1), (Pixels{{5, 5}}));
  EXPECT_EQ(drawLine(2, 2, 2, 12, 1), [] {
    Pixels p;
    for (int y = 2; y <= 11; ++y) p.insert({1, y});
    return p;
  }());
}

TEST(RasterLine, WideLinesAreColumnsAndRows) {
  // x-major width 2: columns of 2 fragments on the segment moved down by 1/2.
  const Pixels w2 = [] {
    Pixels p = run(9, 17, 3);
    p.merge(run(1, 17, 2));
    p.merge(run(1, 8, 1));
    return p;
  }();
  EXPECT_EQ(drawLine(1.1f, 1.9f, 18.3f, 3.2f, 2), w2);
  // y-major width 3 along a column of centres: rows of 3.
  Pixels w3;
  for (int y = 1; y <= 17; ++y) w3.merge(run(3, 5, y));
  EXPECT_EQ(drawLine(4.5f, 1.5f, 4.5f, 18.5f, 3), w3);
  // Width 2 on a centre line: the lower pair of columns (as llvmpipe).
  Pixels w2v;
  for (int y = 3; y <= 14; ++y) w2v.merge(run(2, 3, y));
  EXPECT_EQ(drawLine(3.5f, 3.5f, 3.5f, 15.5f, 2), w2v);
  // Width 0.4 rounds to 0, which GL treats as 1.
  EXPECT_EQ(drawLine(2.5f, 2.5f, 12.5f, 2.5f, 0.4f), run(2, 11, 2));
}

TEST(RasterLine, StippleCountsAcrossSegmentsUntilReset) {
  TestFramebuffer t(40, 4);
  PrimitivePlan pp;
  pp.lineStipple = true;
  pp.lineStipplePattern = 0x00FF;  // bit 0 first: 8 on, 8 off
  pp.lineStippleFactor = 1;
  Rasterizer r;
  r.begin(pp, FragmentPlan{}, t.fb);
  r.resetLineStipple();
  r.line(vert(0.5f, 0.5f), vert(12.5f, 0.5f), 0);   // fragments 0..11
  r.line(vert(12.5f, 0.5f), vert(30.5f, 0.5f), 0);  // continues at 12
  Pixels want = run(0, 7, 0);
  want.merge(run(16, 23, 0));
  EXPECT_EQ(covered(t), want);
  r.resetLineStipple();
  r.line(vert(0.5f, 2.5f), vert(20.5f, 2.5f), 0);
  want.merge(run(0, 7, 2));
  want.merge(run(16, 19, 2));
  EXPECT_EQ(covered(t), want);
  // Factor 2 and a wide line: the whole column follows one stipple bit.
  TestFramebuffer w(40, 6);
  pp.lineStippleFactor = 2;
  pp.lineStipplePattern = 0x0005;  // bits 0 and 2
  pp.lineWidth = 3;
  r.begin(pp, FragmentPlan{}, w.fb);
  r.resetLineStipple();
  r.line(vert(0.5f, 2.5f), vert(32.5f, 2.5f), 0);
  Pixels wide;
  for (int y = 1; y <= 3; ++y) {
    wide.merge(run(0, 1, y));
    wide.merge(run(4, 5, y));
  }
  EXPECT_EQ(covered(w), wide);
  // Fragments clipped away still advance the counter.
  TestFramebuffer c(8, 2);
  pp = PrimitivePlan{};
  pp.lineStipple = true;
  pp.lineStipplePattern = 0x00FF;
  r.begin(pp, FragmentPlan{}, c.fb);
  r.resetLineStipple();
  r.line(vert(-7.5f, 0.5f), vert(7.5f, 0.5f), 0);  // fragments -8..6; -8..-1 on, 0..6 off
  EXPECT_TRUE(covered(c).empty());
}

TEST(RasterLine, InterpolatesColourAndDepthFlatFromFirst) {
  TestFramebuffer t(20, 4, ColorFormat::RGBA32F, 24);
  FragmentPlan fp;
  fp.depthTest = true;
  fp.depthFunc = CompareFunc::Always;
  PrimitivePlan pp;
  pp.perspective = false;
  Rasterizer r;
  r.begin(pp, fp, t.fb);
  r.line(vert(0.5f, 1.5f, 0.0f, 0.0f), vert(16.5f, 1.5f, 1.0f, 1.0f), 0);
  EXPECT_NEAR(readColor(t.fb, 4, 1)[0], 0.25f, 1e-5);
  EXPECT_NEAR(readDepth(t.fb, 8, 1), 0.5f, 1e-5);
  pp.flatShade = true;
  r.begin(pp, fp, t.fb);
  r.line(vert(16.5f, 2.5f, 0.5f, 0.75f), vert(0.5f, 2.5f, 0.5f, 0.0f), 0);
  EXPECT_FLOAT_EQ(readColor(t.fb, 2, 2)[0], 0.75f);
}

TEST(RasterPoint, SizesAndCentres) {
  auto draw = [](float x, float y, float size) {
    TestFramebuffer t(12, 12);
    PrimitivePlan pp;
    pp.pointSize = size;
    Rasterizer r;
    r.begin(pp, FragmentPlan{}, t.fb);
    r.point(vert(x, y), 0);
    return covered(t);
  };
  auto square = [](int x0, int y0, int n) {
    Pixels p;
    for (int y = y0; y < y0 + n; ++y) p.merge(run(x0, x0 + n - 1, y));
    return p;
  };
  EXPECT_EQ(draw(5.5f, 5.5f, 1), square(5, 5, 1));
  EXPECT_EQ(draw(5.0f, 5.0f, 1), square(5, 5, 1));
  EXPECT_EQ(draw(5.2f, 5.7f, 2), square(4, 5, 2));  // even: around the nearest corner
  EXPECT_EQ(draw(5.0f, 5.0f, 2), square(4, 4, 2));
  EXPECT_EQ(draw(5.5f, 5.5f, 3), square(4, 4, 3));  // odd: around the pixel
  EXPECT_EQ(draw(5.9f, 5.1f, 4), square(4, 3, 4));
  EXPECT_EQ(draw(5.5f, 5.5f, 2.6f), square(4, 4, 3));  // rounded size
  EXPECT_EQ(draw(0.2f, 11.9f, 5), square(0, 9, 3));    // -2..2 x 9..13, clipped
  // Scissor clips points like everything else.
  TestFramebuffer t(12, 12);
  PrimitivePlan pp;
  pp.pointSize = 4;
  FragmentPlan fp;
  fp.scissorTest = true;
  fp.scissor = {5, 5, 10, 10};
  Rasterizer r;
  r.begin(pp, fp, t.fb);
  r.point(vert(5.0f, 5.0f, 0.5f), 0);
  EXPECT_EQ(covered(t), square(5, 5, 2));
  EXPECT_EQ(r.fragmentsWritten(), 4u);
}

}  // namespace
}  // namespace softgl::raster
