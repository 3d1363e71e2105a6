// Pixel stores to every colour format, with yUp both ways and row padding;
// read-back; clear with scissor and masks; ancillary buffer allocation.
#include <gtest/gtest.h>

#include <array>
#include <cstring>
#include <vector>

#include "raster/framebuffer_access.hpp"
#include "raster/rasterizer.hpp"
#include "raster_test_util.hpp"

namespace softgl::raster {
namespace {

using test::TestFramebuffer;
using test::vert;

struct FormatCase {
  ColorFormat f;
  std::vector<uint8_t> bytes;  // expected pixel bytes for colour (0.2, 0.4, 0.6, 0.8)
};

std::vector<FormatCase> formatCases() {
  std::vector<FormatCase> c = {{ColorFormat::RGBA8, {51, 102, 153, 204}},
                               {ColorFormat::BGRA8, {153, 102, 51, 204}},
                               {ColorFormat::ARGB8, {204, 51, 102, 153}},
                               {ColorFormat::RGB8, {51, 102, 153}},
                               {ColorFormat::BGR8, {153, 102, 51}}};
  const uint16_t v565 = (6u << 11) | (25u << 5) | 19u;  // round(c * 31|63|31)
  c.push_back(
      {ColorFormat::RGB565, {static_cast<uint8_t>(v565 & 0xFF), static_cast<uint8_t>(v565 >> 8)}});
  std::vector<uint8_t> f(16);
  const float rgba[4] = {0.2f, 0.4f, 0.6f, 0.8f};
  std::memcpy(f.data(), rgba, 16);
  c.push_back({ColorFormat::RGBA32F, f});
  return c;
}

TEST(RasterFormats, StoresEveryFormatBothOrientationsWithPadding) {
  for (const FormatCase& fc : formatCases()) {
    for (bool yUp : {true, false}) {
      const int pad = 3, w = 4, h = 3;
      TestFramebuffer t(w, h, fc.f, 0, yUp, pad, 0xEE);
      const std::vector<uint8_t> before = t.memory;
      Rasterizer r;
      r.begin(PrimitivePlan{}, FragmentPlan{}, t.fb);
      r.point(vert(1.5f, 2.5f, 0.5f, 0.2f, 0.4f, 0.6f, 0.8f), 0);  // window pixel (1, 2)
      const int storedRow = yUp ? 2 : 0;  // yUp = false: stored row 0 is the top row
      const std::size_t bpp = fc.bytes.size();
      const std::size_t at = static_cast<std::size_t>(storedRow * t.fb.color.rowBytes) + bpp;
      for (std::size_t i = 0; i < t.memory.size(); ++i) {
        if (i >= at && i < at + bpp)
          EXPECT_EQ(t.memory[i], fc.bytes[i - at]) << int(fc.f) << " yUp " << yUp << " byte " << i;
        else
          EXPECT_EQ(t.memory[i], before[i]) << int(fc.f) << " yUp " << yUp << " byte " << i;
      }
      const auto c = readColor(t.fb, 1, 2);
      const float tol = fc.f == ColorFormat::RGB565 ? 1.0f / 62 : 1.0f / 510;
      EXPECT_NEAR(c[0], 0.2f, tol);
      EXPECT_NEAR(c[1], 0.4f, tol);
      EXPECT_NEAR(c[2], 0.6f, tol);
      EXPECT_NEAR(c[3], t.fb.color.alphaBits() ? 0.8f : 1.0f, tol);
    }
  }
}

TEST(RasterFormats, RoundingAndClamping) {
  TestFramebuffer t(2, 1);
  writeColor(t.fb, 0, 0, {0.5f / 255 + 1e-4f, 1.5f, -3.0f, 127.5f / 255 - 1e-4f});
  EXPECT_EQ(t.memory[0], 1);    // rounds to nearest
  EXPECT_EQ(t.memory[1], 255);  // clamped
  EXPECT_EQ(t.memory[2], 0);
  EXPECT_EQ(t.memory[3], 127);
  TestFramebuffer f(1, 1, ColorFormat::RGBA32F);
  writeColor(f.fb, 0, 0, {1.5f, -0.5f, 0.25f, 2.0f});
  EXPECT_EQ(readColor(f.fb, 0, 0), (std::array<float, 4>{1.0f, 0.0f, 0.25f, 1.0f}));
  f.fb.color.clampFloat = false;  // OSMesaColorClamp(GL_FALSE)
  writeColor(f.fb, 0, 0, {1.5f, -0.5f, 0.25f, 2.0f});
  EXPECT_EQ(readColor(f.fb, 0, 0), (std::array<float, 4>{1.5f, -0.5f, 0.25f, 2.0f}));
  EXPECT_EQ(t.fb.color.redBits(), 8);
  EXPECT_EQ(TestFramebuffer(1, 1, ColorFormat::RGB565).fb.color.greenBits(), 6);
  EXPECT_EQ(TestFramebuffer(1, 1, ColorFormat::BGR8).fb.color.alphaBits(), 0);
  EXPECT_EQ(f.fb.color.alphaBits(), 32);
}

TEST(RasterClear, ScissorAndMasks) {
  TestFramebuffer t(8, 6, ColorFormat::RGBA8, 24, false, 4, 0);
  t.fb.stencil.bits = 8;
  t.fb.accum.bits = 16;
  ASSERT_TRUE(t.fb.resizeAncillary());
  ClearRequest all;
  all.color = all.depth = all.stencil = all.accum = true;
  all.colorValue = {1, 0.5f, 0, 1};
  all.depthValue = 0.75;
  all.stencilValue = 0xA5;
  all.accumValue = {0.1f, 0.2f, 0.3f, 0.4f};
  clear(t.fb, all);
  for (int y = 0; y < 6; ++y)
    for (int x = 0; x < 8; ++x) {
      EXPECT_EQ(readColor(t.fb, x, y), (std::array<float, 4>{1, 128.0f / 255, 0, 1}));
      EXPECT_NEAR(readDepth(t.fb, x, y), 0.75f, 1e-6);
    }
  EXPECT_EQ(t.fb.stencil.values[5], 0xA5);
  EXPECT_FLOAT_EQ(t.fb.accum.values[4 * 7 + 2], 0.3f);
  for (int i = 0; i < 4; ++i)
    EXPECT_EQ(t.memory[8 * 4 + static_cast<std::size_t>(i)], 0);  // padding
  ClearRequest part;
  part.color = part.depth = part.stencil = part.accum = true;
  part.colorValue = {0, 0, 1, 0};
  part.colorMask = {false, true, true, false};
  part.depthValue = 0.0;
  part.depthWrite = false;
  part.stencilValue = 0x0F;
  part.stencilWriteMask = 0x3C;
  part.accumValue = {};
  part.scissorTest = true;
  part.scissor = {2, 1, 3, 10};  // clipped to the buffer
  clear(t.fb, part);
  for (int y = 0; y < 6; ++y)
    for (int x = 0; x < 8; ++x) {
      const bool in = x >= 2 && x < 5 && y >= 1;
      const auto c = readColor(t.fb, x, y);
      EXPECT_EQ(c[0], 1.0f);
      EXPECT_EQ(c[1], in ? 0.0f : 128.0f / 255);
      EXPECT_EQ(c[2], in ? 1.0f : 0.0f);
      EXPECT_EQ(c[3], 1.0f);
      EXPECT_NEAR(readDepth(t.fb, x, y), 0.75f, 1e-6);  // depth mask off
      const uint8_t s = t.fb.stencil.values[static_cast<std::size_t>(y * 8 + x)];
      EXPECT_EQ(s, in ? ((0xA5 & ~0x3C) | (0x0F & 0x3C)) : 0xA5);
      EXPECT_FLOAT_EQ(t.fb.accum.values[static_cast<std::size_t>(y * 8 + x) * 4], in ? 0.0f : 0.1f);
    }
  part.scissor = {-5, -5, 2, 2};  // empty after clipping
  clear(t.fb, part);
}

// The clear stores whole blocks of pixels: every format, rows that are not a whole number of
// blocks, a scissor box that starts and ends inside a block, rows stored top-down and padded.
TEST(RasterClear, BlockStoresMatchPixelStores) {
  const ColorFormat formats[] = {ColorFormat::RGBA8,  ColorFormat::BGRA8, ColorFormat::ARGB8,
                                 ColorFormat::RGB8,   ColorFormat::BGR8,  ColorFormat::RGB565,
                                 ColorFormat::RGBA32F};
  const std::array<float, 4> first{0.2f, 0.4f, 0.6f, 0.8f}, second{0.9f, 0.1f, 0.3f, 0.5f};
  for (const ColorFormat f : formats)
    for (const bool yUp : {true, false}) {
      constexpr int w = 37, h = 5;
      TestFramebuffer t(w, h, f, 24, yUp, 3, 0xEE);
      TestFramebuffer ref(w, h, f, 24, yUp, 3, 0xEE);
      ClearRequest all;
      all.color = all.depth = true;
      all.colorValue = first;
      all.depthValue = 0.25;
      clear(t.fb, all);
      ClearRequest part = all;
      part.colorValue = second;
      part.depthValue = 0.5;
      part.scissorTest = true;
      part.scissor = {3, 1, 29, 3};
      clear(t.fb, part);
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
          const bool in = x >= 3 && x < 32 && y >= 1 && y < 4;
          writeColor(ref.fb, x, y, in ? second : first);
          EXPECT_NEAR(readDepth(t.fb, x, y), in ? 0.5f : 0.25f, 1e-6) << x << "," << y;
        }
      EXPECT_EQ(t.memory, ref.memory) << "format " << static_cast<int>(f) << " yUp " << yUp;
    }
}

TEST(RasterFramebuffer, ResizeAncillaryBounds) {
  Framebuffer fb;
  fb.color.width = 100;
  fb.color.height = 50;
  fb.depth.bits = 24;
  fb.stencil.bits = 8;
  fb.accum.bits = 16;
  ASSERT_TRUE(fb.resizeAncillary());
  EXPECT_EQ(fb.depth.values.size(), 5000u);
  EXPECT_EQ(fb.stencil.values.size(), 5000u);
  EXPECT_EQ(fb.accum.values.size(), 20000u);
  fb.stencil.bits = 0;
  ASSERT_TRUE(fb.resizeAncillary());
  EXPECT_TRUE(fb.stencil.values.empty());
  fb.color.width = 16385;
  fb.color.height = 16384;
  EXPECT_FALSE(fb.resizeAncillary());
  fb.color.width = 0x7FFFFFFF;
  fb.color.height = 0x7FFFFFFF;
  EXPECT_FALSE(fb.resizeAncillary());
  fb.color.width = -1;
  EXPECT_FALSE(fb.resizeAncillary());
  DepthBuffer d32, d16;
  d32.bits = 32;
  d16.bits = 16;
  EXPECT_EQ(d32.maxValue(), 0xFFFFFFFFu);
  EXPECT_EQ(d16.maxValue(), 0xFFFFu);
}

}  // namespace
}  // namespace softgl::raster
