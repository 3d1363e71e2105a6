// Rasterization and per-fragment state: errors, unchanged state on error,
// polygon stipple unpacking, draw/read buffers, hints.
#include <gtest/gtest.h>

#include "state/fragment/framebuffer_control.hpp"
#include "state/core/hint_flush_finish.hpp"
#include "state/rasterization/points_lines_polygons.hpp"
#include "state/vertex/immediate_input.hpp"

namespace softgl::state {
namespace {

TEST(StateRaster, SizeErrorsKeepTheOldValue) {
  Context ctx({});
  pointSize(ctx, 0);
  EXPECT_EQ(ctx.error, GL_INVALID_VALUE);
  ctx.error = GL_NO_ERROR;
  lineWidth(ctx, -1);
  EXPECT_EQ(ctx.error, GL_INVALID_VALUE);
  EXPECT_EQ(ctx.point.size, 1.0f);
  EXPECT_EQ(ctx.line.width, 1.0f);
  lineStipple(ctx, 1000, 0xF0F0);
  EXPECT_EQ(ctx.line.stippleFactor, 256);  // clamped to [1,256]
  lineStipple(ctx, 0, 0xF0F0);
  EXPECT_EQ(ctx.line.stippleFactor, 1);
}

TEST(StateRaster, PolygonModeCullAndFrontFaceEnums) {
  Context ctx({});
  polygonMode(ctx, GL_FRONT, GL_POINT);
  EXPECT_EQ(ctx.polygon.modeFront, static_cast<GLenum>(GL_POINT));
  EXPECT_EQ(ctx.polygon.modeBack, static_cast<GLenum>(GL_FILL));
  polygonMode(ctx, GL_FRONT_AND_BACK, GL_LINE);
  EXPECT_EQ(ctx.polygon.modeBack, static_cast<GLenum>(GL_LINE));
  polygonMode(ctx, GL_FRONT, GL_TRIANGLES);
  EXPECT_EQ(ctx.error, GL_INVALID_ENUM);
  ctx.error = GL_NO_ERROR;
  polygonMode(ctx, GL_LEFT, GL_FILL);
  EXPECT_EQ(ctx.error, GL_INVALID_ENUM);
  EXPECT_EQ(ctx.polygon.modeFront, static_cast<GLenum>(GL_LINE));
  ctx.error = GL_NO_ERROR;
  cullFace(ctx, GL_CCW);
  EXPECT_EQ(ctx.error, GL_INVALID_ENUM);
  EXPECT_EQ(ctx.polygon.cullFace, static_cast<GLenum>(GL_BACK));
  ctx.error = GL_NO_ERROR;
  frontFace(ctx, GL_BACK);
  EXPECT_EQ(ctx.error, GL_INVALID_ENUM);
  frontFace(ctx, GL_CW);
  EXPECT_EQ(ctx.polygon.frontFace, static_cast<GLenum>(GL_CW));
}

TEST(StateRaster, PolygonStippleUnpacksWithThePixelStore) {
  // 32 rows of 8 bytes (row length 64 px), 2 rows and 8 pixels skipped, LSB first.
  std::array<GLubyte, 8 * 34> data{};
  PixelStore unpack;
  unpack.rowLength = 64;
  unpack.skipRows = 2;
  unpack.skipPixels = 8;
  unpack.lsbFirst = true;
  unpack.alignment = 8;
  data[2 * 8 + 1] = 0x01;   // row 0: first bit after the skip -> x 0
  data[33 * 8 + 4] = 0x80;  // row 31: byte 4 bit 7 -> bit 8*3+7 -> x 31
  const StippleBytes s = unpackBitmap32(unpack, data.data());
  EXPECT_EQ(s[0], 0x80);
  EXPECT_EQ(s[31 * 4 + 3], 0x01);
  int ones = 0;
  for (uint8_t b : s) ones += __builtin_popcount(b);
  EXPECT_EQ(ones, 2);

  // Default unpack state: 4-byte rows, MSB first; the bytes come through as is.
  std::array<GLubyte, 128> plain{};
  for (size_t i = 0; i < plain.size(); ++i) plain[i] = static_cast<GLubyte>(i * 7);
  const StippleBytes p = unpackBitmap32(PixelStore{}, plain.data());
  EXPECT_TRUE(std::equal(p.begin(), p.end(), plain.begin()));
}

TEST(StateFragment, ScissorDepthAndClearValues) {
  Context ctx({});
  scissor(ctx, 0, 0, -1, 5);
  EXPECT_EQ(ctx.error, GL_INVALID_VALUE);
  ctx.error = GL_NO_ERROR;
  depthFunc(ctx, GL_ALWAYS + 1);
  EXPECT_EQ(ctx.error, GL_INVALID_ENUM);
  EXPECT_EQ(ctx.depth.func, static_cast<GLenum>(GL_LESS));
  ctx.error = GL_NO_ERROR;
  clearColor(ctx, -1, 0.5f, 2, 1);
  EXPECT_EQ(ctx.colorBuffer.clearColor, glm::vec4(0, 0.5f, 1, 1));
  clearDepth(ctx, 7);
  EXPECT_EQ(ctx.depth.clear, 1.0);
  clearAccum(ctx, -2, 0.5f, 2, 0);
  EXPECT_EQ(ctx.accum.clear, glm::vec4(-1, 0.5f, 1, 0));
  clear(ctx, GL_COLOR_BUFFER_BIT | 0x1);
  EXPECT_EQ(ctx.error, GL_INVALID_VALUE);
  ctx.error = GL_NO_ERROR;
  begin(ctx, GL_POINTS);
  clear(ctx, GL_COLOR_BUFFER_BIT);
  EXPECT_EQ(ctx.error, GL_INVALID_OPERATION);
  ctx.error = GL_NO_ERROR;
  flush(ctx);
  EXPECT_EQ(ctx.error, GL_INVALID_OPERATION);
  end(ctx);
}

TEST(StateFragment, DrawAndReadBuffersOfASingleBufferedContext) {
  Context ctx({});
  for (GLenum ok : {GL_FRONT, GL_LEFT, GL_FRONT_LEFT, GL_FRONT_AND_BACK, GL_NONE}) {
    drawBuffer(ctx, ok);
    EXPECT_EQ(ctx.error, GL_NO_ERROR) << std::hex << ok;
    EXPECT_EQ(ctx.colorBuffer.drawBuffer, ok);
  }
  for (GLenum missing : {GL_BACK, GL_BACK_LEFT, GL_RIGHT, GL_FRONT_RIGHT, GL_AUX0}) {
    drawBuffer(ctx, missing);
    EXPECT_EQ(ctx.error, GL_INVALID_OPERATION) << std::hex << missing;
    ctx.error = GL_NO_ERROR;
    readBuffer(ctx, missing);
    EXPECT_EQ(ctx.error, GL_INVALID_OPERATION) << std::hex << missing;
    ctx.error = GL_NO_ERROR;
  }
  EXPECT_EQ(ctx.colorBuffer.drawBuffer, static_cast<GLenum>(GL_NONE));
  readBuffer(ctx, GL_FRONT_AND_BACK);
  EXPECT_EQ(ctx.error, GL_INVALID_ENUM);
  ctx.error = GL_NO_ERROR;
  drawBuffer(ctx, GL_TRIANGLES);
  EXPECT_EQ(ctx.error, GL_INVALID_ENUM);

  Context dbl({.doubleBuffer = true});
  EXPECT_EQ(dbl.colorBuffer.drawBuffer, static_cast<GLenum>(GL_BACK));
  drawBuffer(dbl, GL_FRONT);
  drawBuffer(dbl, GL_BACK);
  EXPECT_EQ(dbl.error, GL_NO_ERROR);
}

TEST(StateMisc, HintTargetsAndModes) {
  Context ctx({});
  hint(ctx, GL_PERSPECTIVE_CORRECTION_HINT, GL_NICEST);
  hint(ctx, GL_GENERATE_MIPMAP_HINT, GL_FASTEST);
  EXPECT_EQ(ctx.error, GL_NO_ERROR);
  EXPECT_EQ(ctx.hints.perspectiveCorrection, static_cast<GLenum>(GL_NICEST));
  hint(ctx, GL_FOG_HINT, GL_FILL);
  EXPECT_EQ(ctx.error, GL_INVALID_ENUM);
  EXPECT_EQ(ctx.hints.fog, static_cast<GLenum>(GL_DONT_CARE));
  ctx.error = GL_NO_ERROR;
  hint(ctx, GL_LINE_SMOOTH, GL_NICEST);  // the capability, not the hint target
  EXPECT_EQ(ctx.error, GL_INVALID_ENUM);
}

}  // namespace
}  // namespace softgl::state
