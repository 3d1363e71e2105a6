// Pixel unpacking (raster/pixel_unpack): every format and type, the packed
// GL 1.2 types, byte swapping, alignment, row length, image height, skips,
// bitmaps, and the extent that bounds what an unpack reads.
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#include "raster/pixel_pack.hpp"
#include "raster/pixel_unpack.hpp"
#include "raster_test_util.hpp"

namespace softgl::raster {
namespace {

using F = PixelFormat;
using T = PixelType;

template <typename E>
std::vector<uint8_t> bytesOf(std::initializer_list<E> elements) {
  std::vector<uint8_t> b(elements.size() * sizeof(E));
  std::memcpy(b.data(), std::data(elements), b.size());
  return b;
}

// Unpacks a w x 1 row of tightly packed data to RGBA.
std::vector<float> row(F f, T t, const std::vector<uint8_t>& data, int w, UnpackLayout l = {}) {
  l.alignment = 1;
  EXPECT_LE(unpackExtent(f, t, l, w, 1, 1), data.size());
  std::vector<float> out(4 * static_cast<size_t>(w), -7.0f);
  unpackColor(f, t, l, w, 1, 1, data.data(), out.data());
  return out;
}

void expectRgba(const std::vector<float>& v, size_t pixel, std::array<double, 4> want) {
  for (size_t c = 0; c < 4; ++c)
    EXPECT_NEAR(v[4 * pixel + c], want[c], 1e-6) << "pixel " << pixel << " channel " << c;
}

TEST(RasterPixelUnpack, UnsignedAndSignedComponentsFollowTable29) {
  auto v = row(F::RGBA, T::UByte, bytesOf<uint8_t>({0, 255, 51, 128}), 1);
  expectRgba(v, 0, {0.0, 1.0, 0.2, 128.0 / 255.0});
  v = row(F::RGBA, T::Byte, bytesOf<int8_t>({-128, 127, 0, -1}), 1);
  expectRgba(v, 0, {-1.0, 1.0, 1.0 / 255.0, -1.0 / 255.0});
  v = row(F::RGB, T::UShort, bytesOf<uint16_t>({65535, 0, 13107}), 1);
  expectRgba(v, 0, {1.0, 0.0, 0.2, 1.0});
  v = row(F::RGB, T::Short, bytesOf<int16_t>({-32768, 32767, 0}), 1);
  expectRgba(v, 0, {-1.0, 1.0, 1.0 / 65535.0, 1.0});
  v = row(F::RGBA, T::UInt, bytesOf<uint32_t>({0xFFFFFFFFu, 0, 0x80000000u, 0x33333333u}), 1);
  expectRgba(v, 0, {1.0, 0.0, 2147483648.0 / 4294967295.0, 0.2});
  v = row(F::RGBA, T::Int,
          bytesOf<int32_t>({std::numeric_limits<int32_t>::min(), 2147483647, 0, 0}), 1);
  expectRgba(v, 0, {-1.0, 1.0, 1.0 / 4294967295.0, 1.0 / 4294967295.0});
  // Floats pass unclamped.
  v = row(F::RGBA, T::Float, bytesOf<float>({-0.5f, 2.0f, 0.25f, 1.5f}), 1);
  expectRgba(v, 0, {-0.5, 2.0, 0.25, 1.5});
}

TEST(RasterPixelUnpack, FormatsFillMissingChannels) {
  const auto d = bytesOf<uint8_t>({51, 102});
  expectRgba(row(F::Red, T::UByte, d, 1), 0, {0.2, 0, 0, 1});
  expectRgba(row(F::Green, T::UByte, d, 1), 0, {0, 0.2, 0, 1});
  expectRgba(row(F::Blue, T::UByte, d, 1), 0, {0, 0, 0.2, 1});
  expectRgba(row(F::Alpha, T::UByte, d, 1), 0, {0, 0, 0, 0.2});
  // GL 1.5 §3.6.4: luminance is copied to R, G and B.
  const auto lum = row(F::Luminance, T::UByte, d, 2);
  expectRgba(lum, 0, {0.2, 0.2, 0.2, 1});
  expectRgba(lum, 1, {0.4, 0.4, 0.4, 1});
  expectRgba(row(F::LuminanceAlpha, T::UByte, d, 1), 0, {0.2, 0.2, 0.2, 0.4});
  const auto bgr = bytesOf<uint8_t>({51, 102, 153, 204});
  expectRgba(row(F::BGR, T::UByte, bgr, 1), 0, {0.6, 0.4, 0.2, 1});
  expectRgba(row(F::BGRA, T::UByte, bgr, 1), 0, {0.6, 0.4, 0.2, 0.8});
  expectRgba(row(F::RGB, T::UByte, bgr, 1), 0, {0.2, 0.4, 0.6, 1});
}

TEST(RasterPixelUnpack, PackedTypesPutTheFirstComponentHighUnlessReversed) {
  // 3_3_2: R in bits 7-5, G 4-2, B 1-0; 2_3_3_REV: R in 2-0, G 5-3, B 7-6.
  expectRgba(row(F::RGB, T::UByte332, bytesOf<uint8_t>({0xE1}), 1), 0, {1, 0, 1.0 / 3, 1});
  expectRgba(row(F::RGB, T::UByte233Rev, bytesOf<uint8_t>({0x47}), 1), 0, {1, 0, 1.0 / 3, 1});
  expectRgba(row(F::RGB, T::UShort565, bytesOf<uint16_t>({0xF800 | (21 << 5) | 3}), 1), 0,
             {1, 21.0 / 63, 3.0 / 31, 1});
  expectRgba(row(F::RGB, T::UShort565Rev, bytesOf<uint16_t>({0x001F | (21 << 5) | (3 << 11)}), 1),
             0, {1, 21.0 / 63, 3.0 / 31, 1});
  expectRgba(row(F::RGBA, T::UShort4444, bytesOf<uint16_t>({0x1234}), 1), 0,
             {1.0 / 15, 2.0 / 15, 3.0 / 15, 4.0 / 15});
  expectRgba(row(F::RGBA, T::UShort4444Rev, bytesOf<uint16_t>({0x1234}), 1), 0,
             {4.0 / 15, 3.0 / 15, 2.0 / 15, 1.0 / 15});
  // BGRA: the element's first component is blue.
  expectRgba(row(F::BGRA, T::UShort4444, bytesOf<uint16_t>({0x1234}), 1), 0,
             {3.0 / 15, 2.0 / 15, 1.0 / 15, 4.0 / 15});
  expectRgba(
      row(F::RGBA, T::UShort5551, bytesOf<uint16_t>({(7u << 11) | (9u << 6) | (30u << 1) | 1u}), 1),
      0, {7.0 / 31, 9.0 / 31, 30.0 / 31, 1});
  expectRgba(row(F::RGBA, T::UShort1555Rev, bytesOf<uint16_t>({7u | (9u << 5) | (30u << 10)}), 1),
             0, {7.0 / 31, 9.0 / 31, 30.0 / 31, 0});
  expectRgba(row(F::RGBA, T::UInt8888, bytesOf<uint32_t>({0x11223344u}), 1), 0,
             {0x11 / 255.0, 0x22 / 255.0, 0x33 / 255.0, 0x44 / 255.0});
  expectRgba(row(F::RGBA, T::UInt8888Rev, bytesOf<uint32_t>({0x11223344u}), 1), 0,
             {0x44 / 255.0, 0x33 / 255.0, 0x22 / 255.0, 0x11 / 255.0});
  expectRgba(row(F::BGRA, T::UInt8888Rev, bytesOf<uint32_t>({0x11223344u}), 1), 0,
             {0x22 / 255.0, 0x33 / 255.0, 0x44 / 255.0, 0x11 / 255.0});
  const uint32_t w1010102 = (1023u << 22) | (100u << 12) | (5u << 2) | 2u;
  expectRgba(row(F::RGBA, T::UInt1010102, bytesOf<uint32_t>({w1010102}), 1), 0,
             {1, 100.0 / 1023, 5.0 / 1023, 2.0 / 3});
  const uint32_t w2101010 = 1023u | (100u << 10) | (5u << 20) | (1u << 30);
  expectRgba(row(F::RGBA, T::UInt2101010Rev, bytesOf<uint32_t>({w2101010}), 1), 0,
             {1, 100.0 / 1023, 5.0 / 1023, 1.0 / 3});
}

TEST(RasterPixelUnpack, SwapBytesReversesEachElement) {
  UnpackLayout l;
  l.swapBytes = true;
  expectRgba(row(F::Red, T::UShort, bytesOf<uint8_t>({0xFF, 0x00}), 1, l), 0,
             {65280.0 / 65535, 0, 0, 1});  // bytes FF 00 read as 0xFF00
  expectRgba(row(F::RGB, T::UShort565, bytesOf<uint8_t>({0xF8, 0x00}), 1, l), 0, {1, 0, 0, 1});
  expectRgba(row(F::RGBA, T::UInt8888, bytesOf<uint8_t>({0x11, 0x22, 0x33, 0x44}), 1, l), 0,
             {0x11 / 255.0, 0x22 / 255.0, 0x33 / 255.0, 0x44 / 255.0});
  float f = 0.75f;
  std::vector<uint8_t> fb(4);
  std::memcpy(fb.data(), &f, 4);
  std::swap(fb[0], fb[3]);
  std::swap(fb[1], fb[2]);
  expectRgba(row(F::Alpha, T::Float, fb, 1, l), 0, {0, 0, 0, 0.75});
  // Bytes are single elements: nothing to swap.
  expectRgba(row(F::RGB, T::UByte, bytesOf<uint8_t>({51, 0, 0}), 1, l), 0, {0.2, 0, 0, 1});
}

TEST(RasterPixelUnpack, AlignmentRowLengthAndSkipsSelectTheRectangle) {
  // A 6-pixel-wide RGB UByte image, rows padded to 4 bytes: 18 -> 20 bytes.
  // Unpack the 2 x 2 rectangle starting at pixel 3 of row 1.
  UnpackLayout l;
  l.rowLength = 6;
  l.skipPixels = 3;
  l.skipRows = 1;
  std::vector<uint8_t> img(20 * 3);
  for (size_t i = 0; i < img.size(); ++i) img[i] = static_cast<uint8_t>(i);
  EXPECT_EQ(unpackExtent(F::RGB, T::UByte, l, 2, 2, 1), 20u * 2 + 9 + 6);  // row 2, pixel 5 end
  std::vector<float> out(16);
  unpackColor(F::RGB, T::UByte, l, 2, 2, 1, img.data(), out.data());
  for (int r = 0; r < 2; ++r)
    for (int p = 0; p < 2; ++p)
      for (int c = 0; c < 3; ++c) {
        const int byte = (1 + r) * 20 + (3 + p) * 3 + c;
        EXPECT_FLOAT_EQ(out[static_cast<size_t>(4 * (2 * r + p) + c)],
                        static_cast<float>(byte) / 255.0f);
      }
  // Alignment 8 pads rows of 2-byte elements; none when the element is as large.
  l = {};
  l.alignment = 8;
  EXPECT_EQ(unpackExtent(F::Luminance, T::UShort, l, 3, 2, 1), 8u + 6u);
  EXPECT_EQ(unpackExtent(F::RGBA, T::Float, l, 3, 2, 1), 48u + 48u);
  l.alignment = 2;
  EXPECT_EQ(unpackExtent(F::RGB, T::UByte, l, 3, 2, 1), 10u + 9u);
  EXPECT_EQ(unpackExtent(F::RGB, T::UByte, l, 0, 2, 1), 0u);
}

TEST(RasterPixelUnpack, ImageHeightAndSkipImagesStepThroughAVolume) {
  // 2 x 2 x 2 luminance bytes in images of 3 rows of 2 (alignment 1).
  UnpackLayout l;
  l.alignment = 1;
  l.imageHeight = 3;
  l.skipImages = 1;
  std::vector<uint8_t> vol(6 * 3);
  for (size_t i = 0; i < vol.size(); ++i) vol[i] = static_cast<uint8_t>(10 * i);
  EXPECT_EQ(unpackExtent(F::Luminance, T::UByte, l, 2, 2, 2), 6u + 6u + 4u);
  std::vector<float> out(4 * 8);
  unpackColor(F::Luminance, T::UByte, l, 2, 2, 2, vol.data(), out.data());
  const int want[8] = {6, 7, 8, 9, 12, 13, 14, 15};
  for (size_t i = 0; i < 8; ++i)
    EXPECT_FLOAT_EQ(out[4 * i], static_cast<float>(10 * want[i]) / 255.0f);
}

TEST(RasterPixelUnpack, ExtentSaturatesInsteadOfOverflowing) {
  UnpackLayout l;
  l.rowLength = std::numeric_limits<int>::max();
  l.skipRows = std::numeric_limits<int>::max();
  l.imageHeight = std::numeric_limits<int>::max();
  l.skipImages = std::numeric_limits<int>::max();
  const size_t e = unpackExtent(F::RGBA, T::Float, l, std::numeric_limits<int>::max(),
                                std::numeric_limits<int>::max(), std::numeric_limits<int>::max());
  EXPECT_EQ(e, std::numeric_limits<size_t>::max());
}

TEST(RasterPixelUnpack, ReadsNoByteOutsideTheExtent) {
  // Each rectangle is unpacked from a buffer exactly as long as its extent;
  // under the address sanitizer any read past it fails the test.
  for (const T t : {T::UByte, T::Short, T::Float, T::UShort565, T::UInt2101010Rev}) {
    UnpackLayout l;
    l.alignment = 8;
    l.rowLength = 5;
    l.skipPixels = 2;
    l.skipRows = 1;
    const F f = isPackedType(t) ? (packedComponents(t) == 3 ? F::RGB : F::RGBA) : F::LuminanceAlpha;
    const size_t n = unpackExtent(f, t, l, 3, 2, 1);
    auto* data = new uint8_t[n];
    std::memset(data, 0x40, n);
    std::vector<float> out(4 * 6);
    unpackColor(f, t, l, 3, 2, 1, data, out.data());
    delete[] data;
  }
}

TEST(RasterPixelUnpack, DepthIsNormalizedAndNotClamped) {
  UnpackLayout l;
  l.alignment = 1;
  std::vector<float> out(3);
  const auto u = bytesOf<uint16_t>({0, 65535, 32768});
  unpackDepth(T::UShort, l, 3, 1, u.data(), out.data());
  EXPECT_FLOAT_EQ(out[0], 0.0f);
  EXPECT_FLOAT_EQ(out[1], 1.0f);
  EXPECT_FLOAT_EQ(out[2], 32768.0f / 65535.0f);
  const auto f = bytesOf<float>({-1.0f, 0.5f, 3.0f});
  unpackDepth(T::Float, l, 3, 1, f.data(), out.data());
  EXPECT_FLOAT_EQ(out[0], -1.0f);
  EXPECT_FLOAT_EQ(out[2], 3.0f);
  const auto ui = bytesOf<uint32_t>({0xFFFFFFFFu, 0, 0});
  unpackDepth(T::UInt, l, 3, 1, ui.data(), out.data());
  EXPECT_FLOAT_EQ(out[0], 1.0f);
}

TEST(RasterPixelUnpack, IndicesAreIntegers) {
  UnpackLayout l;
  std::vector<uint32_t> out(4);
  const auto b = bytesOf<int8_t>({-1, 5, 127, -128});
  l.alignment = 1;
  unpackIndex(T::Byte, l, 4, 1, b.data(), out.data());
  EXPECT_EQ(out, (std::vector<uint32_t>{0xFFFFFFFFu, 5, 127, 0xFFFFFF80u}));
  const auto f = bytesOf<float>({2.75f, -3.5f, std::numeric_limits<float>::quiet_NaN(), 1e30f});
  unpackIndex(T::Float, l, 4, 1, f.data(), out.data());
  EXPECT_EQ(out, (std::vector<uint32_t>{2, 0xFFFFFFFDu, 0, 0}));
  l.swapBytes = true;
  const auto us = bytesOf<uint8_t>({0x01, 0x02, 0x00, 0xFF});
  unpackIndex(T::UShort, l, 2, 1, us.data(), out.data());
  EXPECT_EQ(out[0], 0x0102u);
  EXPECT_EQ(out[1], 0x00FFu);
  // Rows of indices follow the alignment too: 3 bytes -> 4.
  l = {};
  const auto rows = bytesOf<uint8_t>({1, 2, 3, 99, 4, 5, 6});
  std::vector<uint32_t> two(6);
  unpackIndex(T::UByte, l, 3, 2, rows.data(), two.data());
  EXPECT_EQ(two, (std::vector<uint32_t>{1, 2, 3, 4, 5, 6}));
}

TEST(RasterPixelUnpack, BitmapsHonourBitOrderSkipsAndAlignment) {
  UnpackLayout l;  // alignment 4: 10 bits -> 2 bytes -> 4 per row
  const std::vector<uint8_t> bits = {0xA5, 0xC0, 0xEE, 0xEE, 0x01, 0x40, 0xEE, 0xEE};
  EXPECT_EQ(bitmapExtent(l, 10, 2), 4u + 2u);
  std::vector<uint8_t> out(20);
  unpackBitmap(l, 10, 2, bits.data(), out.data());
  const std::vector<uint8_t> msb = {1, 0, 1, 0, 0, 1, 0, 1, 1, 1, 0, 0, 0, 0, 0, 0, 0, 1, 0, 1};
  EXPECT_EQ(out, msb);
  l.lsbFirst = true;
  unpackBitmap(l, 10, 2, bits.data(), out.data());
  const std::vector<uint8_t> lsb = {1, 0, 1, 0, 0, 1, 0, 1, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  EXPECT_EQ(out, lsb);
  // Skip 6 pixels and 1 row: 3 bits starting at bit 6 of row 1.
  l = {};
  l.alignment = 1;
  l.rowLength = 16;
  l.skipPixels = 6;
  l.skipRows = 1;
  const std::vector<uint8_t> two = {0x00, 0x00, 0x02, 0x80};
  EXPECT_EQ(bitmapExtent(l, 3, 1), 4u);
  std::vector<uint8_t> o3(3);
  unpackBitmap(l, 3, 1, two.data(), o3.data());
  EXPECT_EQ(o3, (std::vector<uint8_t>{1, 0, 1}));
}

// Index runs of image 1 of a 3D rectangle: typed elements after the skipped
// image, and GL_BITMAP rows that lie imageHeight rows apart like typed ones.
TEST(RasterPixelUnpack, IndexRunsOfLaterImages) {
  UnpackLayout l;
  l.alignment = 1;
  l.imageHeight = 3;
  l.skipImages = 1;
  l.skipPixels = 1;
  std::vector<uint8_t> bytes(4 * 3 * 3);
  for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<uint8_t>(i);
  std::vector<uint8_t> bits;
  std::vector<uint32_t> out(2);
  // Image 1 after the skipped one is image 2 in memory: row 1 starts at 2 * 12 + 4.
  unpackIndexRun(T::UByte, l, 4, 2, 1, 1, 1, 2, bytes.data(), bits, out.data());
  EXPECT_EQ(out, (std::vector<uint32_t>{30, 31}));  // + skip pixel 1 + first 1
  const std::vector<uint8_t> rows = {0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x5A};
  // Bitmap rows of 1 byte: image 2 (skip 1 + image 1), row 2 is byte 2 * 3 + 2 = 8.
  unpackIndexRun(std::nullopt, l, 8, 3, 1, 2, 2, 2, rows.data(), bits, out.data());
  EXPECT_EQ(out, (std::vector<uint32_t>{1, 1}));  // bits 3 and 4 of 0x5A = 01011010
  l.lsbFirst = true;
  unpackIndexRun(std::nullopt, l, 8, 3, 1, 2, 0, 2, rows.data(), bits, out.data());
  EXPECT_EQ(out, (std::vector<uint32_t>{1, 0}));  // bits 1 and 2 from the low end
}

}  // namespace
}  // namespace softgl::raster

namespace softgl::raster {
namespace {

// packColor is the inverse of unpackColor: every byte pattern of every
// colour format and type in [0,1] comes back unchanged (luminance excepted:
// it packs as R + G + B).
TEST(RasterPixelPackColor, RoundTripsEveryTypeThroughFloat) {
  // 32-bit integers do not survive float (24-bit mantissa): tested above.
  const std::array<T, 17> types = {
      T::UByte,         T::Byte,          T::UShort,        T::Short,        T::Float,
      T::UByte332,      T::UByte233Rev,   T::UShort565,     T::UShort565Rev, T::UShort4444,
      T::UShort4444Rev, T::UShort5551,    T::UShort1555Rev, T::UInt8888,     T::UInt8888Rev,
      T::UInt1010102,   T::UInt2101010Rev};
  for (const T t : types) {
    std::vector<F> formats = {F::Red, F::Alpha, F::RGB, F::BGR, F::RGBA, F::BGRA};
    if (isPackedType(t))
      formats =
          packedComponents(t) == 3 ? std::vector<F>{F::RGB} : std::vector<F>{F::RGBA, F::BGRA};
    for (const F f : formats) {
      UnpackLayout ul;
      ul.alignment = 2;
      ul.rowLength = 5;
      ul.skipPixels = 1;
      ul.swapBytes = true;
      const int w = 3, h = 2;
      const size_t n = unpackExtent(f, t, ul, w, h, 1);
      std::vector<uint8_t> src(n);
      for (size_t i = 0; i < n; ++i) src[i] = static_cast<uint8_t>(37 * i + 11);
      // Packing clamps to [0,1] (GL 1.5 §4.3.2): signed types round-trip only
      // non-negative values.
      if (t == T::Byte || t == T::Short)
        for (uint8_t& b : src) b &= 0x7F;
      if (t == T::Float)  // finite floats only: set each element's exponent byte
        for (size_t i = ul.swapBytes ? 0 : 3; i < n; i += 4) src[i] = 0x3F;
      std::vector<float> rgba(4 * w * h);
      unpackColor(f, t, ul, w, h, 1, src.data(), rgba.data());
      PackLayout pl;
      pl.alignment = ul.alignment;
      pl.rowLength = ul.rowLength;
      pl.skipPixels = ul.skipPixels;
      pl.swapBytes = ul.swapBytes;
      std::vector<uint8_t> dst(n, 0xEE);
      const std::vector<double> wide(rgba.begin(), rgba.end());
      packColor(f, t, pl, w, h, 1, wide.data(), false, dst.data());
      const size_t stride = rowStride(f, t, pl, w), pixel = pixelBytes(f, t);
      for (size_t i = 0; i < n; ++i) {
        const size_t col = i % stride;
        const bool inside = col >= pixel && col < pixel * (1 + w);
        EXPECT_EQ(dst[i], inside ? src[i] : 0xEE)
            << "type " << int(t) << " format " << int(f) << " byte " << i;
      }
    }
  }
}

TEST(RasterPixelPackColor, LuminanceSumsAndClampsFixedPoint) {
  const std::vector<double> rgba = {0.25, 0.25, 0.25, 0.5, 0.5, 0.5, 0.5, 2.0};
  PackLayout l;
  l.alignment = 1;
  std::vector<uint8_t> out(4);
  packColor(F::LuminanceAlpha, T::UByte, l, 2, 1, 1, rgba.data(), false, out.data());
  EXPECT_EQ(out, (std::vector<uint8_t>{191, 128, 255, 255}));
  std::vector<float> f(2);
  packColor(F::Luminance, T::Float, l, 2, 1, 1, rgba.data(), false, f.data());
  EXPECT_FLOAT_EQ(f[1], 1.5f);  // float output unclamped unless asked
  packColor(F::Luminance, T::Float, l, 2, 1, 1, rgba.data(), true, f.data());
  EXPECT_FLOAT_EQ(f[1], 1.0f);
}

TEST(RasterPixelPackColor, ImagesUseImageHeightAndSkipImages) {
  PackLayout l;
  l.alignment = 1;
  l.imageHeight = 2;
  l.skipImages = 1;
  const std::vector<double> rgba = {1, 0, 0, 1, 0.2, 0, 0, 1};  // 1 x 1 x 2
  std::vector<uint8_t> out(6, 0xEE);
  packColor(F::Red, T::UByte, l, 1, 1, 2, rgba.data(), false, out.data());
  EXPECT_EQ(out, (std::vector<uint8_t>{0xEE, 0xEE, 255, 0xEE, 51, 0xEE}));
}

// GL 1.5 table 4.7: c * (2^32 - 1) for c = k / 255 is k's byte replicated, and
// the signed conversion floor(c * (2^32 - 1) / 2) that value halved; both exact.
TEST(RasterPixelPackColor, ThirtyTwoBitTypesAreExactForStoredBytes) {
  std::vector<double> rgba(4 * 256);
  for (std::size_t k = 0; k < 256; ++k)
    for (std::size_t c = 0; c < 4; ++c) rgba[4 * k + c] = static_cast<double>(k) / 255.0;
  PackLayout l;
  std::vector<uint32_t> u(256);
  std::vector<int32_t> s(256);
  packColor(F::Red, T::UInt, l, 256, 1, 1, rgba.data(), true, u.data());
  packColor(F::Alpha, T::Int, l, 256, 1, 1, rgba.data(), true, s.data());
  for (uint32_t k = 0; k < 256; ++k) {
    EXPECT_EQ(u[k], k * 0x01010101u) << k;
    EXPECT_EQ(s[k], static_cast<int32_t>(k * 0x01010101u >> 1)) << k;
  }
}

TEST(RasterPixelPackColor, ReadPixelsThirtyTwoBitTypesAreExact) {
  test::TestFramebuffer rgba8(256, 1);
  for (std::size_t k = 0; k < 256; ++k)
    for (std::size_t c = 0; c < 4; ++c) rgba8.memory[4 * k + c] = static_cast<uint8_t>(k);
  PackLayout l;
  std::vector<uint32_t> u(256);
  std::vector<int32_t> s(256);
  readPixels(rgba8.fb, {0, 0, 256, 1}, F::Green, T::UInt, l, true, u.data());
  readPixels(rgba8.fb, {0, 0, 256, 1}, F::Blue, T::Int, l, true, s.data());
  for (uint32_t k = 0; k < 256; ++k) {
    EXPECT_EQ(u[k], k * 0x01010101u) << k;
    EXPECT_EQ(s[k], static_cast<int32_t>(k * 0x01010101u >> 1)) << k;
  }
  // 5-bit red: round(k / 31 * (2^32 - 1)), computed here in integers.
  test::TestFramebuffer rgb565(32, 1, ColorFormat::RGB565);
  for (uint16_t k = 0; k < 32; ++k) {
    const auto v = static_cast<uint16_t>(k << 11);
    std::memcpy(&rgb565.memory[2 * k], &v, 2);
  }
  readPixels(rgb565.fb, {0, 0, 32, 1}, F::Red, T::UInt, l, true, u.data());
  for (uint64_t k = 0; k < 32; ++k)
    EXPECT_EQ(u[k], static_cast<uint32_t>((k * 0xFFFFFFFFull * 2 + 31) / 62)) << k;
}

}  // namespace
}  // namespace softgl::raster
