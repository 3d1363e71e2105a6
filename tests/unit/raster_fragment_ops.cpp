// Fragment operations: blending, stencil tables, logic op, alpha test counts,
// GL_FRONT_AND_BACK into a double-buffered framebuffer, accumulation.
#include <gtest/gtest.h>

#include "raster/accum.hpp"
#include "raster/fragment_ops_stages.hpp"
#include "raster/framebuffer_access.hpp"
#include "raster/rasterizer.hpp"
#include "raster_test_util.hpp"

namespace softgl::raster {
namespace {

using test::TestFramebuffer;
using test::vert;

// A triangle covering pixel (2,2) of an 8x8 buffer, in colour c.
void cover(Rasterizer& r, std::array<float, 4> c) {
  r.triangle(vert(0, 0, 0.5f, c[0], c[1], c[2], c[3]), vert(16, 0, 0.5f, c[0], c[1], c[2], c[3]),
             vert(0, 16, 0.5f, c[0], c[1], c[2], c[3]), 0);
}

TEST(RasterFragmentOps, BlendSrcAlphaOneMinusSrcAlpha) {
  TestFramebuffer t(8, 8, ColorFormat::RGBA32F);
  writeColor(t.fb, 2, 2, {0.0f, 1.0f, 0.5f, 1.0f});
  FragmentPlan fp;
  fp.ops.blend.enabled = true;
  fp.ops.blend.srcRGB = fp.ops.blend.srcAlpha = BlendFactor::SrcAlpha;
  fp.ops.blend.dstRGB = fp.ops.blend.dstAlpha = BlendFactor::OneMinusSrcAlpha;
  Rasterizer r;
  r.begin(PrimitivePlan{}, fp, t.fb);
  cover(r, {1.0f, 0.0f, 0.0f, 0.25f});
  const auto c = readColor(t.fb, 2, 2);
  EXPECT_FLOAT_EQ(c[0], 0.25f);
  EXPECT_FLOAT_EQ(c[1], 0.75f);
  EXPECT_FLOAT_EQ(c[2], 0.375f);
  EXPECT_FLOAT_EQ(c[3], 0.25f * 0.25f + 0.75f);
}

TEST(RasterFragmentOps, BlendMinIgnoresFactorsAndSaturateAlphaIsOne) {
  TestFramebuffer t(8, 8, ColorFormat::RGBA32F);
  writeColor(t.fb, 2, 2, {0.5f, 0.5f, 0.5f, 0.5f});
  FragmentPlan fp;
  fp.ops.blend.enabled = true;
  fp.ops.blend.equation = BlendEquation::Min;
  fp.ops.blend.srcRGB = BlendFactor::Zero;
  Rasterizer r;
  r.begin(PrimitivePlan{}, fp, t.fb);
  cover(r, {0.25f, 0.75f, 0.5f, 1.0f});
  EXPECT_EQ(readColor(t.fb, 2, 2), (std::array<float, 4>{0.25f, 0.5f, 0.5f, 0.5f}));

  fp.ops.blend.equation = BlendEquation::Add;
  fp.ops.blend.srcRGB = fp.ops.blend.srcAlpha = BlendFactor::SrcAlphaSaturate;
  fp.ops.blend.dstRGB = fp.ops.blend.dstAlpha = BlendFactor::Zero;
  writeColor(t.fb, 2, 2, {0.5f, 0.5f, 0.5f, 0.75f});
  r.begin(PrimitivePlan{}, fp, t.fb);
  cover(r, {1.0f, 1.0f, 1.0f, 0.5f});
  const auto c = readColor(t.fb, 2, 2);
  EXPECT_FLOAT_EQ(c[0], 0.25f);  // min(0.5, 1 - 0.75)
  EXPECT_FLOAT_EQ(c[3], 0.5f);   // alpha factor 1
}

TEST(RasterFragmentOps, StencilUpdateTablesWrapClampAndMask) {
  StencilPlan p;
  p.fail = StencilOp::IncrWrap;
  p.zfail = StencilOp::Decr;
  p.zpass = StencilOp::Replace;
  p.ref = 0xA5;
  p.writeMask = 0x0F;
  std::array<std::array<uint8_t, 256>, 3> t{};
  buildStencilUpdate(p, t);
  EXPECT_EQ(t[0][0xFF], 0xF0);  // wraps to 0, only the low nibble is written
  EXPECT_EQ(t[0][0x01], 0x02);
  EXPECT_EQ(t[1][0x00], 0x00);  // DECR clamps at 0
  EXPECT_EQ(t[2][0x30], 0x35);
}

TEST(RasterFragmentOps, LogicOpXorOnBytes) {
  TestFramebuffer t(8, 8, ColorFormat::RGBA8);
  writeColor(t.fb, 2, 2, {0x0F / 255.0f, 0xF0 / 255.0f, 0x55 / 255.0f, 1.0f});
  FragmentPlan fp;
  fp.ops.logicOpEnabled = true;
  fp.ops.logicOp = LogicOp::Xor;
  fp.ops.blend.enabled = false;
  Rasterizer r;
  r.begin(PrimitivePlan{}, fp, t.fb);
  cover(r, {0xFF / 255.0f, 0xFF / 255.0f, 0xAA / 255.0f, 0.0f});
  const uint8_t* p = t.memory.data() + (2 * 8 + 2) * 4;
  EXPECT_EQ(p[0], 0xF0);
  EXPECT_EQ(p[1], 0x0F);
  EXPECT_EQ(p[2], 0xFF);
  EXPECT_EQ(p[3], 0xFF);
}

TEST(RasterFragmentOps, AlphaTestKillsAndCountsOnlySurvivors) {
  TestFramebuffer t(8, 8, ColorFormat::RGBA8);
  FragmentPlan fp;
  fp.ops.alpha.enabled = true;
  fp.ops.alpha.func = CompareFunc::Greater;
  fp.ops.alpha.ref = 0.5f;
  fp.colorMask = {false, false, false, false};
  Rasterizer r;
  r.begin(PrimitivePlan{}, fp, t.fb);
  cover(r, {1, 1, 1, 0.5f});
  EXPECT_EQ(r.fragmentsWritten(), 0u);
  cover(r, {1, 1, 1, 0.75f});
  EXPECT_GT(r.fragmentsWritten(), 0u);
}

TEST(RasterFragmentOps, FrontAndBackWritesBothBuffersCountsOnce) {
  TestFramebuffer t(8, 8, ColorFormat::RGBA8);
  t.fb.ownBack = true;
  ASSERT_TRUE(t.fb.resizeAncillary());
  ASSERT_TRUE(t.fb.doubleBuffered());
  FragmentPlan fp;
  fp.ops.drawBuffers = kDrawFrontAndBack;
  fp.ops.blend.enabled = true;
  fp.ops.blend.dstRGB = fp.ops.blend.dstAlpha = BlendFactor::One;  // ONE, ONE: adds
  writeColor(t.fb.back, 2, 2, {0.0f, 0.5f, 0.0f, 0.0f});
  Rasterizer r;
  r.begin(PrimitivePlan{}, fp, t.fb);
  cover(r, {0.5f, 0.0f, 0.0f, 1.0f});
  const auto front = readColor(t.fb.color, 2, 2);
  const auto back = readColor(t.fb.back, 2, 2);
  EXPECT_NEAR(front[0], 0.5f, 1.0f / 255);
  EXPECT_EQ(front[1], 0.0f);
  EXPECT_NEAR(back[0], 0.5f, 1.0f / 255);
  EXPECT_NEAR(back[1], 0.5f, 1.0f / 255);  // blended with its own destination
  uint64_t covered = 0;
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) covered += readColor(t.fb.color, x, y)[0] > 0;
  EXPECT_EQ(r.fragmentsWritten(), covered);

  t.fb.readBack = true;
  EXPECT_NEAR(readColor(t.fb, 2, 2)[1], 0.5f, 1.0f / 255);  // reads follow glReadBuffer
}

TEST(RasterFragmentOps, AccumLoadMultReturnQuantizes) {
  TestFramebuffer t(4, 4, ColorFormat::RGBA32F);
  t.fb.accum.bits = 16;
  ASSERT_TRUE(t.fb.resizeAncillary());
  writeColor(t.fb, 1, 1, {0.5f, 0.25f, 1.0f, 1.0f});
  AccumRequest req;
  req.rect = {0, 0, 4, 4};
  req.op = AccumOp::Load;
  req.value = 1.0f;
  accumulate(t.fb, req);
  req.op = AccumOp::Mult;
  req.value = 0.5f;
  accumulate(t.fb, req);
  req.op = AccumOp::Add;
  req.value = 2.0f;  // clamps to 1
  req.rect = {0, 0, 1, 1};
  accumulate(t.fb, req);
  req.op = AccumOp::Return;
  req.value = 1.0f;
  req.rect = {0, 0, 4, 4};
  accumulate(t.fb, req);
  const auto c = readColor(t.fb, 1, 1);
  EXPECT_NEAR(c[0], 0.25f, 1.0f / 32767);
  EXPECT_NEAR(c[1], 0.125f, 1.0f / 32767);
  EXPECT_EQ(readColor(t.fb, 0, 0)[0], 1.0f);
}

}  // namespace
}  // namespace softgl::raster
