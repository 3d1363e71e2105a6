// Colour sum (GL 1.5 §3.9): primary + secondary RGB, clamped; alpha untouched.
#include <gtest/gtest.h>

#include "raster/framebuffer_access.hpp"
#include "raster/rasterizer.hpp"
#include "raster_test_util.hpp"

namespace softgl::raster {
namespace {

using test::TestFramebuffer;
using test::vert;

std::array<float, 4> drawWithSecondary(bool colorSum) {
  TestFramebuffer t(8, 8, ColorFormat::RGBA32F);
  PrimitivePlan pp;
  pp.varyingCount = kSecondaryB + 1;
  FragmentPlan fp;
  fp.colorSum = colorSum;
  Rasterizer r;
  r.begin(pp, fp, t.fb);
  Vertex a = vert(0, 0, 0.5f, 0.25f, 0.75f, 0.0f, 0.5f);
  a.v[kSecondaryR] = 0.5f;
  a.v[kSecondaryG] = 0.5f;
  a.v[kSecondaryB] = 0.125f;
  Vertex b = a, c = a;
  b.x = 16;
  c.y = 16;
  r.triangle(a, b, c, 0);
  return readColor(t.fb, 2, 2);
}

TEST(RasterColorSum, AddsSecondaryAndClamps) {
  const auto on = drawWithSecondary(true);
  EXPECT_FLOAT_EQ(on[0], 0.75f);
  EXPECT_FLOAT_EQ(on[1], 1.0f);  // 0.75 + 0.5 clamps
  EXPECT_FLOAT_EQ(on[2], 0.125f);
  EXPECT_FLOAT_EQ(on[3], 0.5f);  // alpha has no secondary term
}

TEST(RasterColorSum, OffLeavesPrimaryAlone) {
  const auto off = drawWithSecondary(false);
  EXPECT_FLOAT_EQ(off[0], 0.25f);
  EXPECT_FLOAT_EQ(off[1], 0.75f);
  EXPECT_FLOAT_EQ(off[2], 0.0f);
}

}  // namespace
}  // namespace softgl::raster
