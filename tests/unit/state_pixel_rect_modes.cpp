// glDrawPixels, glCopyPixels, glBitmap and glClear outside GL_RENDER
// (GL 1.5 §5.2, §5.3): feedback tokens with the raster position's vertex,
// selection hits from glRasterPos/glWindowPos, and an untouched framebuffer.
#define GL_GLEXT_PROTOTYPES
#include <array>
#include <vector>

#include "state_queries_support.hpp"

#include <GL/glext.h>

namespace softgl {
namespace {

using state::apitest::error;
using state::apitest::getInt;
using state::apitest::TestContext;

bool untouched(const TestContext& t) {
  for (uint8_t p : t.pixels)
    if (p != 0) return false;
  return true;
}

TEST(StatePixelRectModes, PixelCommandsFeedBackTheRasterPosition) {
  TestContext t(4, 4);
  std::array<GLfloat, 64> buf{};
  glFeedbackBuffer(64, GL_4D_COLOR_TEXTURE, buf.data());
  glRenderMode(GL_FEEDBACK);
  glColor4f(0.25f, 0.5f, 0.75f, 1.0f);
  glTexCoord4f(1, 2, 3, 4);
  glWindowPos3f(1.5f, 2.0f, 0.5f);
  const std::array<GLubyte, 64> pixels = {255, 255, 255, 255};
  glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
  glCopyPixels(0, 0, 2, 2, GL_COLOR);
  glBitmap(8, 1, 0, 0, 1.0f, -1.0f, pixels.data());        // moves the raster position
  glDrawPixels(0, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);  // an empty image has a token too
  glRasterPos2f(5, 5);                                     // outside: invalid
  glBitmap(8, 1, 0, 0, 1, 1, pixels.data());               // nothing at all
  glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
  const GLint n = glRenderMode(GL_RENDER);
  ASSERT_EQ(n, 4 * 13);
  const std::array<float, 13> drawn = {
      float(GL_DRAW_PIXEL_TOKEN), 1.5f, 2, 0.5f, 1, 0.25f, 0.5f, 0.75f, 1, 1, 2, 3, 4};
  for (std::size_t i = 0; i < drawn.size(); ++i) EXPECT_EQ(buf[i], drawn[i]) << i;
  EXPECT_EQ(buf[13], float(GL_COPY_PIXEL_TOKEN));
  EXPECT_EQ(buf[26], float(GL_BITMAP_TOKEN));
  EXPECT_EQ(buf[39], float(GL_DRAW_PIXEL_TOKEN));
  EXPECT_EQ(buf[40], 2.5f);  // moved by the bitmap
  EXPECT_EQ(buf[41], 1.0f);
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
  EXPECT_TRUE(untouched(t));
}

TEST(StatePixelRectModes, ErrorsComeBeforeTheToken) {
  TestContext t(4, 4);
  std::array<GLfloat, 16> buf{};
  glFeedbackBuffer(16, GL_2D, buf.data());
  glRenderMode(GL_FEEDBACK);
  glWindowPos2i(1, 1);
  glDrawPixels(1, 1, GL_RGBA, GL_BYTE + 100, nullptr);
  EXPECT_EQ(error(), GLenum(GL_INVALID_ENUM));
  glCopyPixels(0, 0, -1, 1, GL_COLOR);
  EXPECT_EQ(error(), GLenum(GL_INVALID_VALUE));
  EXPECT_EQ(glRenderMode(GL_RENDER), 0);
}

TEST(StatePixelRectModes, RasterPositionsAreSelectionHits) {
  TestContext t(4, 4);
  std::array<GLuint, 32> buf{};
  glSelectBuffer(32, buf.data());
  glRenderMode(GL_SELECT);
  glInitNames();
  glPushName(1);
  glRasterPos3f(0, 0, -0.5f);  // window z 0.25
  glDrawPixels(0, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glLoadName(2);
  glRasterPos3f(2, 0, 0);  // outside the view volume: no hit
  glLoadName(3);
  glWindowPos3f(1, 1, 1.0f);
  EXPECT_EQ(glRenderMode(GL_RENDER), 2);
  const std::array<GLuint, 8> want = {1, 1073741824u, 1073741824u, 1,
                                      1, 4294967295u, 4294967295u, 3};
  for (std::size_t i = 0; i < want.size(); ++i) EXPECT_EQ(buf[i], want[i]) << i;
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
}

TEST(StatePixelRectModes, ClearChangesNothingOutsideRender) {
  TestContext t(4, 4);
  std::array<GLuint, 8> sel{};
  glSelectBuffer(8, sel.data());
  glClearColor(1, 1, 1, 1);
  glRenderMode(GL_SELECT);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  glClear(0x80000000u);  // errors still count
  EXPECT_EQ(error(), GLenum(GL_INVALID_VALUE));
  glRenderMode(GL_RENDER);
  EXPECT_TRUE(untouched(t));
  glClear(GL_COLOR_BUFFER_BIT);
  EXPECT_EQ(t.at(3, 3)[0], 255);
}

// glReadPixels(GL_STENCIL_INDEX, GL_BITMAP): shift, offset and S_TO_S apply
// before bit 0 is packed (GL 1.5 §4.3.2). Mesa 22.3 hangs on this read, so
// it has no conformance case.
TEST(StatePixelRectModes, StencilBitmapReadsApplyTheTransfer) {
  TestContext t(8, 1);
  for (std::size_t x = 0; x < 8; ++x) t.fb.stencil.values[x] = static_cast<uint8_t>(x);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  const auto read = [] {
    GLubyte b = 0x5A;
    glReadPixels(0, 0, 8, 1, GL_STENCIL_INDEX, GL_BITMAP, &b);
    return b;
  };
  EXPECT_EQ(read(), 0x55);  // odd values: 0b01010101, MSB first
  glPixelTransferi(GL_INDEX_SHIFT, -1);
  EXPECT_EQ(read(), 0x33);  // bit 1
  glPixelTransferi(GL_INDEX_SHIFT, 0);
  glPixelTransferi(GL_INDEX_OFFSET, 1);
  EXPECT_EQ(read(), 0xAA);
  glPixelTransferi(GL_INDEX_OFFSET, 0);
  const std::array<GLuint, 4> map = {1, 1, 0, 0};  // indices masked by 3
  glPixelMapuiv(GL_PIXEL_MAP_S_TO_S, 4, map.data());
  glPixelTransferi(GL_MAP_STENCIL, GL_TRUE);
  EXPECT_EQ(read(), 0xCC);
  glPixelTransferi(GL_MAP_STENCIL, GL_FALSE);
  glPixelStorei(GL_PACK_LSB_FIRST, GL_TRUE);
  EXPECT_EQ(read(), 0xAA);
  // A read mostly outside the window packs zeros there and stays in bounds.
  std::array<GLubyte, 4> wide{};
  glReadPixels(-8, 0, 24, 1, GL_STENCIL_INDEX, GL_BITMAP, wide.data());
  EXPECT_EQ(wide[0], 0);
  EXPECT_EQ(wide[1], 0xAA);
  EXPECT_EQ(wide[2], 0);
  EXPECT_EQ(wide[3], 0);
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
}

}  // namespace
}  // namespace softgl
