// Pixel packing (raster/pixel_pack) and glReadPixels through the entry point:
// formats, types, alignment, row length, skips, byte swapping, and no byte
// written outside the rectangle.
#include <array>
#include <cstring>
#include <vector>

#include "raster/framebuffer_access.hpp"
#include "raster/pixel_pack.hpp"
#include "state_queries_support.hpp"

namespace softgl {
namespace {

using state::apitest::error;
using state::apitest::TestContext;

// Fills the colour buffer with a pattern: pixel (x, y) = (10x, 10y + 1, 100, 200).
void fillPattern(TestContext& t) {
  for (int y = 0; y < t.fb.height(); ++y)
    for (int x = 0; x < t.fb.width(); ++x) {
      uint8_t* p = raster::pixelRow(t.fb.color, y) + 4 * x;
      p[0] = static_cast<uint8_t>(10 * x);
      p[1] = static_cast<uint8_t>(10 * y + 1);
      p[2] = 100;
      p[3] = 200;
    }
}

TEST(RasterPixelPack, RowStrideFollowsAlignmentAndRowLength) {
  using raster::PixelFormat;
  using raster::PixelType;
  raster::PackLayout l;
  EXPECT_EQ(raster::rowStride(PixelFormat::RGB, PixelType::UByte, l, 5), 16u);  // 15 -> 16
  l.alignment = 1;
  EXPECT_EQ(raster::rowStride(PixelFormat::RGB, PixelType::UByte, l, 5), 15u);
  l.alignment = 8;
  l.rowLength = 3;
  EXPECT_EQ(raster::rowStride(PixelFormat::Luminance, PixelType::UShort, l, 5), 8u);
  // Elements at least as large as the alignment are never padded.
  l.alignment = 2;
  EXPECT_EQ(raster::rowStride(PixelFormat::Alpha, PixelType::Float, l, 3), 12u);
  EXPECT_EQ(raster::pixelBytes(PixelFormat::RGBA, PixelType::UShort565), 2u);
}

TEST(RasterPixelPack, ReadPixelsRgbaUnsignedByte) {
  TestContext t(4, 3);
  fillPattern(t);
  std::array<GLubyte, 4 * 4 * 3> out{};
  glReadPixels(0, 0, 4, 3, GL_RGBA, GL_UNSIGNED_BYTE, out.data());
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
  EXPECT_EQ(0, std::memcmp(out.data(), t.pixels.data(), out.size()));
}

TEST(RasterPixelPack, AlignmentRowLengthAndSkipsLeaveOtherBytesAlone) {
  TestContext t(4, 4);
  fillPattern(t);
  glPixelStorei(GL_PACK_ALIGNMENT, 8);
  glPixelStorei(GL_PACK_ROW_LENGTH, 5);  // 15 bytes of RGB -> 16 per row
  glPixelStorei(GL_PACK_SKIP_ROWS, 1);
  glPixelStorei(GL_PACK_SKIP_PIXELS, 2);
  std::vector<GLubyte> out(16 * 4, 0xEE);
  glReadPixels(1, 2, 2, 2, GL_RGB, GL_UNSIGNED_BYTE, out.data());
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
  for (size_t i = 0; i < out.size(); ++i) {
    const size_t row = i / 16, col = i % 16;
    const bool inside = row >= 1 && row < 3 && col >= 6 && col < 12;
    if (!inside) {
      EXPECT_EQ(out[i], 0xEE) << "byte " << i;
      continue;
    }
    const int x = 1 + static_cast<int>((col - 6) / 3), y = 2 + static_cast<int>(row - 1);
    const int channel = static_cast<int>((col - 6) % 3);
    const int expected = channel == 0 ? 10 * x : channel == 1 ? 10 * y + 1 : 100;
    EXPECT_EQ(out[i], expected) << "byte " << i;
  }
}

TEST(RasterPixelPack, SingleChannelAndLuminanceFormats) {
  TestContext t(2, 1);
  fillPattern(t);
  GLubyte v[4] = {};
  glReadPixels(1, 0, 1, 1, GL_RED, GL_UNSIGNED_BYTE, v);
  EXPECT_EQ(v[0], 10);
  glReadPixels(1, 0, 1, 1, GL_GREEN, GL_UNSIGNED_BYTE, v);
  EXPECT_EQ(v[0], 1);
  glReadPixels(1, 0, 1, 1, GL_BLUE, GL_UNSIGNED_BYTE, v);
  EXPECT_EQ(v[0], 100);
  glReadPixels(1, 0, 1, 1, GL_ALPHA, GL_UNSIGNED_BYTE, v);
  EXPECT_EQ(v[0], 200);
  glReadPixels(1, 0, 1, 1, GL_LUMINANCE, GL_UNSIGNED_BYTE, v);
  EXPECT_EQ(v[0], 111);  // R + G + B
  glReadPixels(1, 0, 1, 1, GL_BGRA, GL_UNSIGNED_BYTE, v);
  EXPECT_EQ(v[0], 100);
  EXPECT_EQ(v[2], 10);
  EXPECT_EQ(v[3], 200);
  glClearColor(0.5f, 0.5f, 0.5f, 0.25f);
  glClear(GL_COLOR_BUFFER_BIT);
  glReadPixels(0, 0, 1, 1, GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, v);
  EXPECT_EQ(v[0], 255);  // 1.5 clamped to 1
  EXPECT_EQ(v[1], 64);
  GLfloat f[3] = {};
  glReadPixels(0, 0, 1, 1, GL_BGR, GL_FLOAT, f);
  EXPECT_FLOAT_EQ(f[0], 128.0f / 255.0f);
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
}

TEST(RasterPixelPack, IntegerTypesAndByteSwapping) {
  TestContext t(1, 1);
  glClearColor(1.0f, 0.0f, 0.2f, 0.6f);
  glClear(GL_COLOR_BUFFER_BIT);
  GLushort us[4] = {};
  glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_SHORT, us);
  EXPECT_EQ(us[0], 65535);
  EXPECT_EQ(us[1], 0);
  EXPECT_EQ(us[2], 51 * 257);  // 0.2 stored as 51/255
  GLbyte b[4] = {};
  glReadPixels(0, 0, 1, 1, GL_RGBA, GL_BYTE, b);
  EXPECT_EQ(b[0], 127);
  EXPECT_EQ(b[1], 0);
  EXPECT_EQ(b[2], 25);  // floor(255 * 0.2 / 2)
  GLuint ui[4] = {};
  glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_INT, ui);
  EXPECT_EQ(ui[0], 0xFFFFFFFFu);
  GLint si[4] = {};
  glReadPixels(0, 0, 1, 1, GL_RGBA, GL_INT, si);
  EXPECT_EQ(si[0], 2147483647);
  glPixelStorei(GL_PACK_SWAP_BYTES, GL_TRUE);
  glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_SHORT, us);
  EXPECT_EQ(us[2], static_cast<GLushort>(((51 * 257) >> 8) | (((51 * 257) & 0xFF) << 8)));
  GLfloat f = 0;
  glReadPixels(0, 0, 1, 1, GL_RED, GL_FLOAT, &f);
  uint32_t bits = 0;
  std::memcpy(&bits, &f, 4);
  EXPECT_EQ(bits, 0x0000803Fu);  // 1.0f with its bytes reversed
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
}

TEST(RasterPixelPack, PackedTypes) {
  TestContext t(1, 1);
  glClearColor(1.0f, 0.0f, 0.2f, 0.6f);  // stored 255, 0, 51, 153
  glClear(GL_COLOR_BUFFER_BIT);
  GLuint p = 0;
  glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_INT_8_8_8_8, &p);
  EXPECT_EQ(p, 0xFF003399u);
  glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_INT_8_8_8_8_REV, &p);
  EXPECT_EQ(p, 0x993300FFu);
  GLushort s = 0;
  glReadPixels(0, 0, 1, 1, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, &s);
  EXPECT_EQ(s, (31u << 11) | (0u << 5) | 6u);  // 0.2 * 31 = 6.2
  glReadPixels(0, 0, 1, 1, GL_BGRA, GL_UNSIGNED_SHORT_1_5_5_5_REV, &s);
  EXPECT_EQ(s, (1u << 15) | (31u << 10) | 6u);  // B in the low bits, A on top
  glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, &s);
  EXPECT_EQ(error(), GLenum(GL_INVALID_OPERATION));
}

TEST(RasterPixelPack, DepthAndStencil) {
  TestContext t(2, 2, 24, 8);
  glClearDepth(0.5);
  glClearStencil(0x5A);
  glClear(GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  GLfloat d = 0;
  glReadPixels(1, 1, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &d);
  EXPECT_NEAR(d, 0.5f, 1e-7f);
  GLuint du = 0;
  t.fb.depth.values[0] = t.fb.depth.maxValue();
  glReadPixels(0, 0, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, &du);
  EXPECT_EQ(du, 0xFFFFFFFFu);
  GLushort ds = 0;
  glReadPixels(1, 0, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT, &ds);
  EXPECT_EQ(ds, 32768);
  GLubyte st[8] = {};  // rows of 2 bytes, padded to the alignment of 4
  glReadPixels(0, 0, 2, 2, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, st);
  EXPECT_EQ(st[5], 0x5A);
  EXPECT_EQ(st[2], 0);  // padding is not written
  GLfloat sf = 0;
  glReadPixels(0, 0, 1, 1, GL_STENCIL_INDEX, GL_FLOAT, &sf);
  EXPECT_EQ(sf, 90.0f);
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
}

TEST(RasterPixelPack, OutsideTheWindowIsSafe) {
  TestContext t(2, 2);
  fillPattern(t);
  std::vector<GLubyte> out(4 * 4 * 4, 0xEE);
  glReadPixels(-1, -1, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, out.data());
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
  EXPECT_EQ(out[(1 * 4 + 1) * 4 + 0], 0);   // window pixel (0,0)
  EXPECT_EQ(out[(1 * 4 + 2) * 4 + 0], 10);  // window pixel (1,0)
  EXPECT_EQ(out[(2 * 4 + 1) * 4 + 1], 11);  // window pixel (0,1)
  std::vector<GLubyte> far(16, 0xEE);
  glReadPixels(1000000, -1000000, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, far.data());
  EXPECT_EQ(far[0], 0);
}

TEST(RasterPixelPack, ReadPixelsErrors) {
  TestContext t(2, 2, 0, 0);
  GLubyte v[16] = {};
  glReadPixels(0, 0, -1, 1, GL_RGBA, GL_UNSIGNED_BYTE, v);
  EXPECT_EQ(error(), GLenum(GL_INVALID_VALUE));
  glReadPixels(0, 0, 1, 1, GL_RGBA, GL_DOUBLE, v);
  EXPECT_EQ(error(), GLenum(GL_INVALID_ENUM));
  glReadPixels(0, 0, 1, 1, GL_LIGHTING, GL_UNSIGNED_BYTE, v);
  EXPECT_EQ(error(), GLenum(GL_INVALID_ENUM));
  glReadPixels(0, 0, 1, 1, GL_RGBA, GL_BITMAP, v);
  EXPECT_EQ(error(), GLenum(GL_INVALID_ENUM));
  glReadPixels(0, 0, 1, 1, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, v);
  EXPECT_EQ(error(), GLenum(GL_INVALID_OPERATION));
  glReadPixels(0, 0, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, v);
  EXPECT_EQ(error(), GLenum(GL_INVALID_OPERATION));
  glReadPixels(0, 0, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, v);
  EXPECT_EQ(error(), GLenum(GL_INVALID_OPERATION));
  glBegin(GL_POINTS);
  glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, v);
  glEnd();
  EXPECT_EQ(error(), GLenum(GL_INVALID_OPERATION));
}

TEST(RasterPixelPack, StencilAsBitmap) {
  TestContext t(3, 1, 0, 8);
  t.fb.stencil.values = {1, 2, 3};
  GLubyte v[4] = {0, 0, 0, 0};
  glReadPixels(0, 0, 3, 1, GL_STENCIL_INDEX, GL_BITMAP, v);
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
  EXPECT_EQ(v[0], 0xA0);  // bit 0 of 1, 2, 3 -> 1 0 1, MSB first
}

// A read wider than the pack path's chunk (raster::kPackChunk pixels), partly
// outside the window, with a row length, skips, alignment and pixel transfer:
// every pixel's bytes equal those of a 1 x 1 read of it, and the bytes between
// the rectangle's rows are untouched.
TEST(RasterPixelPack, WideReadMatchesPerPixelReads) {
  constexpr int kW = 3000, kH = 2;
  static_assert(kW > 2 * raster::kPackChunk);
  TestContext t(kW, kH, 24, 8);
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      uint8_t* p = raster::pixelRow(t.fb.color, y) + 4 * x;
      p[0] = static_cast<uint8_t>(x);
      p[1] = static_cast<uint8_t>(x >> 8);
      p[2] = static_cast<uint8_t>(x * 7 + y);
      p[3] = static_cast<uint8_t>(255 - x);
      const auto at = static_cast<size_t>(y * kW + x);
      t.fb.depth.values[at] = static_cast<uint32_t>(x * 5591u + static_cast<uint32_t>(y) * 3u);
      t.fb.stencil.values[at] = static_cast<uint8_t>(x * 3 + y);
    }
  glPixelTransferf(GL_RED_SCALE, 0.5f);
  glPixelTransferf(GL_DEPTH_BIAS, 0.125f);
  glPixelTransferi(GL_INDEX_OFFSET, 3);
  struct Read {
    GLenum format, type;
    size_t pixel;  // bytes
  };
  const Read reads[] = {
      {GL_RGBA, GL_UNSIGNED_BYTE, 4},           {GL_RGB, GL_FLOAT, 12},
      {GL_LUMINANCE_ALPHA, GL_SHORT, 4},        {GL_BGRA, GL_UNSIGNED_SHORT_4_4_4_4_REV, 2},
      {GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, 4}, {GL_DEPTH_COMPONENT, GL_FLOAT, 4},
      {GL_STENCIL_INDEX, GL_UNSIGNED_SHORT, 2},
  };
  constexpr int kX = -5, kWidth = kW + 10, kRowLength = kWidth + 90, kSkipPixels = 7;
  for (const Read& r : reads) {
    SCOPED_TRACE(r.format);
    SCOPED_TRACE(r.type);
    glPixelStorei(GL_PACK_ALIGNMENT, 8);
    glPixelStorei(GL_PACK_ROW_LENGTH, kRowLength);
    glPixelStorei(GL_PACK_SKIP_PIXELS, kSkipPixels);
    glPixelStorei(GL_PACK_SKIP_ROWS, 1);
    const size_t stride = (static_cast<size_t>(kRowLength) * r.pixel + 7) / 8 * 8;
    std::vector<GLubyte> wide(stride * (kH + 1), 0xEE);
    glReadPixels(kX, 0, kWidth, kH, r.format, r.type, wide.data());
    ASSERT_EQ(error(), GLenum(GL_NO_ERROR));
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_PACK_SKIP_ROWS, 0);
    for (int row = 0; row < kH; ++row) {
      const GLubyte* line = wide.data() + stride * static_cast<size_t>(row + 1);
      for (size_t b = 0; b < static_cast<size_t>(kSkipPixels) * r.pixel; ++b)
        ASSERT_EQ(line[b], 0xEE) << "row " << row << " byte " << b;
      for (size_t b = static_cast<size_t>(kSkipPixels + kWidth) * r.pixel; b < stride; ++b)
        ASSERT_EQ(line[b], 0xEE) << "row " << row << " byte " << b;
      for (int i = 0; i < kWidth; ++i) {
        std::array<GLubyte, 16> one{};
        glReadPixels(kX + i, row, 1, 1, r.format, r.type, one.data());
        ASSERT_EQ(0, std::memcmp(one.data(), line + static_cast<size_t>(kSkipPixels + i) * r.pixel,
                                 r.pixel))
            << "pixel " << kX + i << ", " << row;
      }
    }
    for (size_t b = 0; b < stride; ++b) ASSERT_EQ(wide[b], 0xEE) << "skipped row byte " << b;
  }
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
}

}  // namespace
}  // namespace softgl
