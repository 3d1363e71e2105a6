// The bytes of the user's buffer after glClear, for every supported
// (format, type) pair, and the OSMESA_Y_UP / OSMESA_ROW_LENGTH layouts.
#include <GL/osmesa.h>
#include <gtest/gtest.h>

#include <ostream>

#include <cstdint>
#include <cstring>
#include <vector>

namespace {

constexpr int kW = 5, kH = 3;  // odd sizes: no accidental power-of-two strides

struct FormatCase {
  const char* name;
  GLenum format, type;
  std::vector<uint8_t> pixel;  // expected bytes of one pixel after the clear
};

// Keeps ctest's test names short: gtest would otherwise print the raw bytes.
void PrintTo(const FormatCase& c, std::ostream* os) {
  *os << c.name;
}

// Clear colour (1, 0.4, 0, 0.8): every channel distinct, 0.4 * 255 = 102 exactly.
std::vector<FormatCase> formatCases() {
  std::vector<uint8_t> f(16);
  const float rgba[4] = {1.0f, 0.4f, 0.0f, 0.8f};
  std::memcpy(f.data(), rgba, 16);
  return {
      {"RGBA", OSMESA_RGBA, GL_UNSIGNED_BYTE, {0xFF, 0x66, 0x00, 0xCC}},
      {"BGRA", OSMESA_BGRA, GL_UNSIGNED_BYTE, {0x00, 0x66, 0xFF, 0xCC}},
      {"ARGB", OSMESA_ARGB, GL_UNSIGNED_BYTE, {0xCC, 0xFF, 0x66, 0x00}},
      {"RGB", OSMESA_RGB, GL_UNSIGNED_BYTE, {0xFF, 0x66, 0x00}},
      {"BGR", OSMESA_BGR, GL_UNSIGNED_BYTE, {0x00, 0x66, 0xFF}},
      // R=31, G=round(0.4*63)=25, B=0: 0xF800 | 25 << 5 = 0xFB20, little-endian
      {"RGB565", OSMESA_RGB_565, GL_UNSIGNED_SHORT_5_6_5, {0x20, 0xFB}},
      {"RGBAFloat", OSMESA_RGBA, GL_FLOAT, f},
      // As Mesa: float buffers are R,G,B,A whatever the 4-channel format.
      {"BGRAFloat", OSMESA_BGRA, GL_FLOAT, f},
  };
}

class PlatformOSMesaFormat : public testing::TestWithParam<FormatCase> {};

TEST_P(PlatformOSMesaFormat, ClearFillsEveryPixelWithTheFormatsBytes) {
  const FormatCase& k = GetParam();
  const std::size_t bpp = k.pixel.size();
  // One spare row after the image must stay untouched.
  std::vector<uint8_t> buf(bpp * kW * (kH + 1), 0xAB);
  OSMesaContext c = OSMesaCreateContextExt(k.format, 16, 0, 0, nullptr);
  ASSERT_NE(c, nullptr);
  ASSERT_TRUE(OSMesaMakeCurrent(c, buf.data(), k.type, kW, kH));
  glClearColor(1.0f, 0.4f, 0.0f, 0.8f);
  glClear(GL_COLOR_BUFFER_BIT);
  glFinish();
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  for (int p = 0; p < kW * kH; ++p)
    for (std::size_t b = 0; b < bpp; ++b)
      ASSERT_EQ(buf[p * bpp + b], k.pixel[b]) << "pixel " << p << " byte " << b;
  for (std::size_t i = bpp * kW * kH; i < buf.size(); ++i) ASSERT_EQ(buf[i], 0xAB) << i;

  GLint v = -1;
  OSMesaGetIntegerv(OSMESA_FORMAT, &v);
  EXPECT_EQ(v, static_cast<GLint>(k.format));
  OSMesaGetIntegerv(OSMESA_TYPE, &v);
  EXPECT_EQ(v, static_cast<GLint>(k.type));
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(c);
}

INSTANTIATE_TEST_SUITE_P(AllFormats, PlatformOSMesaFormat, testing::ValuesIn(formatCases()),
                         [](const auto& p) { return std::string(p.param.name); });

// Clears the whole buffer black, then the bottom window row white (scissor).
void clearBottomRowWhite() {
  glDisable(GL_SCISSOR_TEST);
  glClearColor(0, 0, 0, 0);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_SCISSOR_TEST);
  glScissor(0, 0, kW, 1);
  glClearColor(1, 1, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glFinish();
}

uint32_t white() {
  return 0xFFFFFFFFu;
}

TEST(PlatformOSMesaLayout, YUpPutsTheBottomRowFirstInMemoryAndYDownLast) {
  std::vector<uint32_t> buf(kW * kH, 0x12345678u);
  OSMesaContext c = OSMesaCreateContext(OSMESA_RGBA, nullptr);
  ASSERT_TRUE(OSMesaMakeCurrent(c, buf.data(), GL_UNSIGNED_BYTE, kW, kH));
  GLint v = -1;
  OSMesaGetIntegerv(OSMESA_Y_UP, &v);
  EXPECT_EQ(v, 1);  // the default
  clearBottomRowWhite();
  for (int x = 0; x < kW; ++x) {
    EXPECT_EQ(buf[x], white()) << x;
    EXPECT_EQ(buf[(kH - 1) * kW + x], 0u) << x;
  }

  OSMesaPixelStore(OSMESA_Y_UP, 0);  // applies to the bound buffer at once
  OSMesaGetIntegerv(OSMESA_Y_UP, &v);
  EXPECT_EQ(v, 0);
  clearBottomRowWhite();
  for (int x = 0; x < kW; ++x) {
    EXPECT_EQ(buf[x], 0u) << x;
    EXPECT_EQ(buf[(kH - 1) * kW + x], white()) << x;
  }
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(c);
}

TEST(PlatformOSMesaLayout, RowLengthIsTheStrideInPixels) {
  constexpr int kRow = kW + 3;
  constexpr uint32_t kUntouched = 0x5A5A5A5Au;
  std::vector<uint32_t> buf(kRow * kH, kUntouched);
  OSMesaContext c = OSMesaCreateContext(OSMESA_BGRA, nullptr);
  ASSERT_TRUE(OSMesaMakeCurrent(c, buf.data(), GL_UNSIGNED_BYTE, kW, kH));
  OSMesaPixelStore(OSMESA_ROW_LENGTH, kRow);
  GLint v = -1;
  OSMesaGetIntegerv(OSMESA_ROW_LENGTH, &v);
  EXPECT_EQ(v, kRow);
  clearBottomRowWhite();
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kRow; ++x) {
      const uint32_t want = x >= kW ? kUntouched : y == 0 ? white() : 0u;
      ASSERT_EQ(buf[y * kRow + x], want) << x << "," << y;
    }
  // Back to 0: rows are `width` pixels apart again.
  OSMesaPixelStore(OSMESA_ROW_LENGTH, 0);
  std::fill(buf.begin(), buf.end(), kUntouched);
  clearBottomRowWhite();
  for (int i = 0; i < kW * kH; ++i) ASSERT_EQ(buf[i], i < kW ? white() : 0u) << i;
  for (int i = kW * kH; i < kRow * kH; ++i) ASSERT_EQ(buf[i], kUntouched) << i;
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(c);
}

TEST(PlatformOSMesaLayout, RowLengthAndYDownTogetherWithThreeBytePixels) {
  constexpr int kRow = kW + 2;
  std::vector<uint8_t> buf(3 * kRow * kH, 0x77);
  OSMesaContext c = OSMesaCreateContext(OSMESA_RGB, nullptr);
  ASSERT_TRUE(OSMesaMakeCurrent(c, buf.data(), GL_UNSIGNED_BYTE, kW, kH));
  OSMesaPixelStore(OSMESA_ROW_LENGTH, kRow);
  OSMesaPixelStore(OSMESA_Y_UP, 0);
  clearBottomRowWhite();
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kRow; ++x)
      for (int b = 0; b < 3; ++b) {
        // memory row kH-1 is the bottom window row
        const uint8_t want = x >= kW ? 0x77 : y == kH - 1 ? 0xFF : 0x00;
        ASSERT_EQ(buf[3 * (y * kRow + x) + b], want) << x << "," << y;
      }
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(c);
}

}  // namespace
