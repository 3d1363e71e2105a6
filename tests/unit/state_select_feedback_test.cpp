// Selection and feedback through the state functions: hit records, overflow
// that never writes past the buffer, feedback tokens, nothing rasterized.
#include <array>
#include <vector>

#include <gtest/gtest.h>

#include "pipeline/feedback_sink.hpp"
#include "state/select_feedback/pixel_rects.hpp"
#include "state/select_feedback/render_mode.hpp"
#include "state/vertex/immediate_input.hpp"

namespace softgl::state {
namespace {

struct Bound {
  std::vector<uint8_t> pixels = std::vector<uint8_t>(8 * 8 * 4, 0);
  raster::Framebuffer fb;
  Context ctx{ContextConfig{}};
  Bound() {
    fb.color = {pixels.data(), 8, 8, 32, true, raster::ColorFormat::RGBA8, true};
    fb.depth.bits = 24;
    fb.resizeAncillary();
    bindFramebuffer(ctx, &fb);
  }
  void triangle(float z) {
    begin(ctx, GL_TRIANGLES);
    vertex(ctx, -1, -1, z, 1);
    vertex(ctx, 1, -1, z, 1);
    vertex(ctx, 0, 1, z, 1);
    end(ctx);
  }
};

TEST(StateSelect, HitRecordsWithScaledDepths) {
  Bound b;
  std::array<GLuint, 16> buf{};
  selectBuffer(b.ctx, 16, buf.data());
  EXPECT_EQ(renderMode(b.ctx, GL_SELECT), 0);
  initNames(b.ctx);
  pushName(b.ctx, 7);
  b.triangle(0.0f);  // window depth 0.5
  pushName(b.ctx, 8);
  b.triangle(1.0f);   // depth 0
  b.triangle(-1.0f);  // depth 1
  EXPECT_EQ(renderMode(b.ctx, GL_RENDER), 2);
  EXPECT_EQ(buf[0], 1u);
  EXPECT_EQ(buf[1], 2147483648u);  // round(0.5 * (2^32 - 1))
  EXPECT_EQ(buf[2], 2147483648u);
  EXPECT_EQ(buf[3], 7u);
  EXPECT_EQ(buf[4], 2u);
  EXPECT_EQ(buf[5], 0u);
  EXPECT_EQ(buf[6], 4294967295u);
  EXPECT_EQ(buf[7], 7u);
  EXPECT_EQ(buf[8], 8u);
  EXPECT_EQ(b.ctx.error, GL_NO_ERROR);
  for (uint8_t p : b.pixels) EXPECT_EQ(p, 0);  // nothing drawn
}

TEST(StateSelect, OverflowStopsAtTheBufferEnd) {
  Bound b;
  std::array<GLuint, 8> buf;
  buf.fill(0xABCDu);
  selectBuffer(b.ctx, 5, buf.data());
  renderMode(b.ctx, GL_SELECT);
  initNames(b.ctx);
  pushName(b.ctx, 1);
  b.triangle(0);
  loadName(b.ctx, 2);  // first record: 4 values
  b.triangle(0);
  EXPECT_EQ(renderMode(b.ctx, GL_RENDER), -1);
  EXPECT_EQ(buf[3], 1u);
  EXPECT_EQ(buf[4], 1u);  // the second record's count, then the buffer ends
  EXPECT_EQ(buf[5], 0xABCDu);
}

TEST(StateSelect, NameStackErrors) {
  Bound b;
  std::array<GLuint, 4> buf{};
  loadName(b.ctx, 1);  // ignored outside GL_SELECT
  EXPECT_EQ(b.ctx.error, GL_NO_ERROR);
  EXPECT_EQ(renderMode(b.ctx, GL_FEEDBACK), 0);  // no feedback buffer yet
  EXPECT_EQ(b.ctx.error, GL_INVALID_OPERATION);
  EXPECT_EQ(b.ctx.selectFeedback.renderMode, static_cast<GLenum>(GL_RENDER));
  b.ctx.error = GL_NO_ERROR;
  selectBuffer(b.ctx, 4, buf.data());
  renderMode(b.ctx, GL_SELECT);
  loadName(b.ctx, 1);
  EXPECT_EQ(b.ctx.error, GL_INVALID_OPERATION);
  b.ctx.error = GL_NO_ERROR;
  popName(b.ctx);
  EXPECT_EQ(b.ctx.error, GL_STACK_UNDERFLOW);
  b.ctx.error = GL_NO_ERROR;
  for (int i = 0; i < kMaxNameStackDepth; ++i) pushName(b.ctx, GLuint(i));
  EXPECT_EQ(b.ctx.error, GL_NO_ERROR);
  pushName(b.ctx, 99);
  EXPECT_EQ(b.ctx.error, GL_STACK_OVERFLOW);
  b.ctx.error = GL_NO_ERROR;
  selectBuffer(b.ctx, 4, buf.data());
  EXPECT_EQ(b.ctx.error, GL_INVALID_OPERATION);
}

TEST(StateFeedback, TokensAndOverflow) {
  Bound b;
  std::array<GLfloat, 16> buf;
  buf.fill(-1);
  feedbackBuffer(b.ctx, 12, GL_2D, buf.data());
  renderMode(b.ctx, GL_FEEDBACK);
  passThrough(b.ctx, 5);
  begin(b.ctx, GL_LINES);
  vertex(b.ctx, 0, 0, 0, 1);  // window (4, 4)
  vertex(b.ctx, 1, 0, 0, 1);  // (8, 4)
  end(b.ctx);
  begin(b.ctx, GL_POINTS);
  vertex(b.ctx, 0, 0, 0, 1);
  end(b.ctx);
  EXPECT_EQ(renderMode(b.ctx, GL_RENDER), 10);
  const std::array<float, 10> want = {float(GL_PASS_THROUGH_TOKEN),
                                      5,
                                      float(GL_LINE_RESET_TOKEN),
                                      4,
                                      4,
                                      8,
                                      4,
                                      float(GL_POINT_TOKEN),
                                      4,
                                      4};
  for (std::size_t i = 0; i < want.size(); ++i) EXPECT_EQ(buf[i], want[i]) << i;
  EXPECT_EQ(buf[10], -1);

  feedbackBuffer(b.ctx, 2, GL_2D, buf.data());
  renderMode(b.ctx, GL_FEEDBACK);
  begin(b.ctx, GL_POINTS);
  vertex(b.ctx, 0, 0, 0, 1);
  end(b.ctx);
  EXPECT_EQ(renderMode(b.ctx, GL_RENDER), -1);
  EXPECT_EQ(buf[2], float(GL_LINE_RESET_TOKEN));  // untouched past the end
}

TEST(StateFeedback, PixelTokenWritesTheRasterVertex) {
  Bound b;
  std::array<GLfloat, 16> buf{};
  feedbackBuffer(b.ctx, 16, GL_3D_COLOR, buf.data());
  raster::Vertex v;
  v.x = 1;
  v.y = 2;
  v.z = 0.5f;
  v.v[raster::kColorR] = 0.25f;
  v.v[raster::kColorA] = 1;
  feedbackPixelToken(b.ctx, GL_BITMAP_TOKEN, v);  // not in feedback mode: nothing
  renderMode(b.ctx, GL_FEEDBACK);
  EXPECT_FALSE(rendersFragments(b.ctx));
  feedbackPixelToken(b.ctx, GL_DRAW_PIXEL_TOKEN, v);
  EXPECT_EQ(renderMode(b.ctx, GL_RENDER), 8);
  const std::array<float, 8> want = {float(GL_DRAW_PIXEL_TOKEN), 1, 2, 0.5f, 0.25f, 0, 0, 1};
  for (std::size_t i = 0; i < want.size(); ++i) EXPECT_EQ(buf[i], want[i]) << i;
}

}  // namespace
}  // namespace softgl::state
