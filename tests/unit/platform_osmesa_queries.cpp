// OSMesaGetIntegerv, OSMesaPixelStore errors, OSMesaGetDepthBuffer,
// OSMesaGetColorBuffer, OSMesaColorClamp, OSMesaPostprocess.
#include <GL/osmesa.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "platform/osmesa_context.hpp"

namespace {

TEST(PlatformOSMesaQueries, GetIntegervReportsTheBinding) {
  GLint v = -1;
  OSMesaGetIntegerv(OSMESA_MAX_WIDTH, &v);  // answered without a context
  EXPECT_EQ(v, 16384);
  OSMesaGetIntegerv(OSMESA_MAX_HEIGHT, &v);
  EXPECT_EQ(v, 16384);
  v = -1;
  OSMesaGetIntegerv(OSMESA_WIDTH, &v);  // no context: untouched
  EXPECT_EQ(v, -1);

  std::vector<uint16_t> buf(7 * 3);
  OSMesaContext c = OSMesaCreateContext(OSMESA_RGB_565, nullptr);
  ASSERT_TRUE(OSMesaMakeCurrent(c, buf.data(), GL_UNSIGNED_SHORT_5_6_5, 7, 3));
  OSMesaGetIntegerv(OSMESA_WIDTH, &v);
  EXPECT_EQ(v, 7);
  OSMesaGetIntegerv(OSMESA_HEIGHT, &v);
  EXPECT_EQ(v, 3);
  OSMesaGetIntegerv(OSMESA_FORMAT, &v);
  EXPECT_EQ(v, OSMESA_RGB_565);
  OSMesaGetIntegerv(OSMESA_TYPE, &v);
  EXPECT_EQ(v, GL_UNSIGNED_SHORT_5_6_5);
  OSMesaGetIntegerv(OSMESA_ROW_LENGTH, &v);
  EXPECT_EQ(v, 0);  // as Mesa: 0 until set, meaning the width
  OSMesaGetIntegerv(OSMESA_Y_UP, &v);
  EXPECT_EQ(v, 1);
  OSMesaPixelStore(OSMESA_Y_UP, 5);
  OSMesaGetIntegerv(OSMESA_Y_UP, &v);
  EXPECT_EQ(v, 1);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));

  v = -7;
  OSMesaGetIntegerv(0x99, &v);
  EXPECT_EQ(v, -7);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_ENUM));
  OSMesaGetIntegerv(OSMESA_WIDTH, nullptr);  // harmless
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(c);
}

TEST(PlatformOSMesaQueries, PixelStoreErrorsLeaveTheLayoutAlone) {
  std::vector<uint32_t> buf(4 * 4);
  OSMesaContext c = OSMesaCreateContext(OSMESA_RGBA, nullptr);
  ASSERT_TRUE(OSMesaMakeCurrent(c, buf.data(), GL_UNSIGNED_BYTE, 4, 4));
  OSMesaPixelStore(OSMESA_ROW_LENGTH, -1);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_VALUE));
  OSMesaPixelStore(0x99, 1);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_ENUM));
  GLint v = -1;
  OSMesaGetIntegerv(OSMESA_ROW_LENGTH, &v);
  EXPECT_EQ(v, 0);
  EXPECT_EQ(c->framebuffer.color.rowBytes, 16);
  OSMesaPixelStore(OSMESA_ROW_LENGTH, 6);
  EXPECT_EQ(c->framebuffer.color.rowBytes, 24);
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(c);
}

// Mesa's report: 2 bytes per value for a 16-bit depth buffer, else 4.
TEST(PlatformOSMesaQueries, DepthBufferValuesAreMesaSizedAndHoldTheClearValue) {
  for (const int bits : {16, 24, 32}) {
    std::vector<uint32_t> buf(6 * 4);
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, bits, 0, 0, nullptr);
    GLint w = -1, h = -1, bpv = -1;
    void* p = &w;
    EXPECT_FALSE(OSMesaGetDepthBuffer(c, &w, &h, &bpv, &p));  // not bound yet: no storage
    ASSERT_TRUE(OSMesaMakeCurrent(c, buf.data(), GL_UNSIGNED_BYTE, 6, 4));
    ASSERT_TRUE(OSMesaGetDepthBuffer(c, &w, &h, &bpv, &p));
    EXPECT_EQ(w, 6);
    EXPECT_EQ(h, 4);
    EXPECT_EQ(bpv, bits == 16 ? 2 : 4);
    ASSERT_NE(p, nullptr);
    // The values as the pointer shows them after glFinish.
    auto value = [&](int i) -> uint32_t {
      return bpv == 2 ? static_cast<const uint16_t*>(p)[i] : static_cast<const uint32_t*>(p)[i];
    };
    glClearDepth(1.0);
    glClear(GL_DEPTH_BUFFER_BIT);
    glFinish();
    const uint32_t maxValue = bits == 32 ? 0xFFFFFFFFu : (1u << bits) - 1u;
    for (int i = 0; i < 6 * 4; ++i) ASSERT_EQ(value(i), maxValue) << bits << " bits, value " << i;
    glClearDepth(0.0);
    glClear(GL_DEPTH_BUFFER_BIT);
    glFinish();
    for (int i = 0; i < 6 * 4; ++i) ASSERT_EQ(value(i), 0u) << bits << " bits, value " << i;
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(c);
  }
}

TEST(PlatformOSMesaQueries, NoDepthBufferReportsFalseAndZeros) {
  std::vector<uint32_t> buf(4);
  OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 0, 8, 0, nullptr);
  ASSERT_TRUE(OSMesaMakeCurrent(c, buf.data(), GL_UNSIGNED_BYTE, 2, 2));
  GLint w = -1, h = -1, bpv = -1;
  void* p = &w;
  EXPECT_FALSE(OSMesaGetDepthBuffer(c, &w, &h, &bpv, &p));
  EXPECT_EQ(w, 0);
  EXPECT_EQ(h, 0);
  EXPECT_EQ(bpv, 0);
  EXPECT_EQ(p, nullptr);
  EXPECT_FALSE(OSMesaGetDepthBuffer(nullptr, &w, &h, &bpv, &p));
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(c);
}

TEST(PlatformOSMesaQueries, ColorBufferIsTheUsersMemory) {
  std::vector<uint8_t> buf(3 * 9 * 2);
  OSMesaContext c = OSMesaCreateContext(OSMESA_BGR, nullptr);
  GLint w = -1, h = -1, f = -1;
  void* p = &w;
  EXPECT_FALSE(OSMesaGetColorBuffer(c, &w, &h, &f, &p));  // never bound
  EXPECT_EQ(p, nullptr);
  ASSERT_TRUE(OSMesaMakeCurrent(c, buf.data(), GL_UNSIGNED_BYTE, 9, 2));
  // Still answered once released: the context keeps its buffer.
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  ASSERT_TRUE(OSMesaGetColorBuffer(c, &w, &h, &f, &p));
  EXPECT_EQ(w, 9);
  EXPECT_EQ(h, 2);
  EXPECT_EQ(f, OSMESA_BGR);
  EXPECT_EQ(p, buf.data());
  OSMesaDestroyContext(c);
}

TEST(PlatformOSMesaQueries, ColorClampSetsTheFloatBuffersClamp) {
  std::vector<float> buf(4 * 4);
  OSMesaContext c = OSMesaCreateContext(OSMESA_RGBA, nullptr);
  ASSERT_TRUE(OSMesaMakeCurrent(c, buf.data(), GL_FLOAT, 2, 2));
  EXPECT_TRUE(c->framebuffer.color.clampFloat);
  OSMesaColorClamp(GL_FALSE);
  EXPECT_FALSE(c->framebuffer.color.clampFloat);
  OSMesaColorClamp(GL_TRUE);
  EXPECT_TRUE(c->framebuffer.color.clampFloat);
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(c);
}

TEST(PlatformOSMesaQueries, PostprocessRefusesToEnableAFilterOutLoud) {
  OSMesaContext c = OSMesaCreateContext(OSMESA_RGBA, nullptr);
  testing::internal::CaptureStderr();
  OSMesaPostprocess(c, "pp_jimenezmlaa", 0);
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
  testing::internal::CaptureStderr();
  OSMesaPostprocess(c, "pp_jimenezmlaa", 8);
  EXPECT_NE(testing::internal::GetCapturedStderr().find("pp_jimenezmlaa"), std::string::npos);
  OSMesaDestroyContext(c);
}

}  // namespace
