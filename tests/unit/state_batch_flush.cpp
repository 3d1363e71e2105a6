// Bounded immediate-mode batches (state/vertex/immediate_input.cpp): a glBegin/glEnd
// drawn in pieces of a few vertices gives the same image, feedback buffer and
// selection hits as the same vertices drawn as one batch, for every primitive
// type, under state that depends on what a piece carries over: flat shading's
// provoking vertex, edge flags in GL_LINE mode, line stipple, two-sided
// lighting with glMaterial inside the batch, polygon offset, culling.
#include <array>
#include <cstdint>
#include <vector>

#include "draw_outputs_support.hpp"
#include "state_queries_support.hpp"

namespace softgl {
namespace {

using drawtest::DrawOutputs;
using drawtest::kModes;
using drawtest::kUnsplit;
using state::apitest::error;
using state::apitest::TestContext;

constexpr int kSize = 64;

// The state each configuration sets before the batch.
enum class Setup { FlatStippledLines, LitTwoSidedOffset, CulledColorMaterial };

void applySetup(Setup s) {
  drawtest::clearWithDepthTest();
  switch (s) {
    case Setup::FlatStippledLines:
      glShadeModel(GL_FLAT);
      glEnable(GL_LINE_STIPPLE);
      glLineStipple(2, 0x39C7);
      glPolygonMode(GL_FRONT, GL_LINE);
      glPolygonMode(GL_BACK, GL_FILL);
      glPointSize(3.0f);
      break;
    case Setup::LitTwoSidedOffset: {
      glEnable(GL_LIGHTING);
      glEnable(GL_LIGHT0);
      glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
      const GLfloat back[] = {0.9f, 0.2f, 0.1f, 1.0f};
      glMaterialfv(GL_BACK, GL_DIFFUSE, back);
      glEnable(GL_POLYGON_OFFSET_FILL);
      glPolygonOffset(2.0f, 3.0f);
      glPolygonMode(GL_BACK, GL_POINT);
      glPointSize(2.0f);
      break;
    }
    case Setup::CulledColorMaterial:
      glEnable(GL_LIGHTING);
      glEnable(GL_LIGHT0);
      glEnable(GL_COLOR_MATERIAL);
      glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
      glEnable(GL_CULL_FACE);
      glCullFace(GL_BACK);
      glEnable(GL_LINE_STIPPLE);
      glLineStipple(1, 0xF0F3);
      glLineWidth(2.0f);
      break;
  }
}

// `count` vertices of pseudo-random positions (both windings), colours,
// normals and edge flags; glMaterial inside the batch every 7th vertex.
void drawBatch(GLenum mode, int count, uint32_t seed) {
  uint32_t r = seed;
  const auto next = [&r] {
    r = r * 1664525u + 1013904223u;
    return static_cast<float>(r >> 8) / static_cast<float>(1u << 24);  // [0, 1)
  };
  glBegin(mode);
  for (int i = 0; i < count; ++i) {
    glColor4f(next(), next(), next(), 1.0f);
    glNormal3f(next() - 0.5f, next() - 0.5f, 1.0f);
    glEdgeFlag(next() < 0.6f ? GL_TRUE : GL_FALSE);
    if (i % 7 == 3) {
      const GLfloat diffuse[] = {next(), next(), next(), 1.0f};
      glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
    }
    glVertex3f(1.8f * next() - 0.9f, 1.8f * next() - 0.9f, next() - 0.5f);
  }
  glEnd();
}

// Draws the batch three times (render, feedback, select) in a fresh context
// with batches flushed every `flushVertices` vertices.
DrawOutputs run(GLenum mode, Setup setup, int count, uint32_t flushVertices) {
  TestContext t(kSize, kSize);
  t.ctx.batch.flushVertices = flushVertices;
  DrawOutputs out;
  applySetup(setup);
  drawBatch(mode, count, 12345u + mode);
  out.image = t.pixels;
  drawtest::captureFeedback(out, [&] { drawBatch(mode, count, 12345u + mode); });
  drawtest::captureSelect(out, [&] {
    glPushName(1);
    drawBatch(mode, count, 12345u + mode);
    glLoadName(2);
    drawBatch(mode, count / 2, 777u + mode);
  });
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
  return out;
}

using FlushCase = drawtest::ModeCase<Setup>;

class StateBatchFlush : public ::testing::TestWithParam<FlushCase> {};

TEST_P(StateBatchFlush, PiecesEqualOneBatch) {
  const FlushCase c = GetParam();
  for (int count : {0, 1, 2, 3, 4, 5, 60, 61, 62, 63}) {
    const DrawOutputs whole = run(c.mode, c.setup, count, kUnsplit);
    for (uint32_t flush : {1u, 4u, 5u, 6u, 7u, 9u, 16u}) {
      SCOPED_TRACE(testing::Message() << count << " vertices, flushed every " << flush);
      drawtest::expectSameOutputs(run(c.mode, c.setup, count, flush), whole);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(AllModes, StateBatchFlush,
                         ::testing::ValuesIn(drawtest::everyModeUnder(
                             {Setup::FlatStippledLines, Setup::LitTwoSidedOffset,
                              Setup::CulledColorMaterial})));

// The pieces really are bounded: a batch never holds more than the flush
// count plus a primitive's worth, except GL_POLYGON, which stays whole.
TEST(StateBatchFlushBound, BatchStaysSmallExceptPolygon) {
  TestContext t(kSize, kSize);
  t.ctx.batch.flushVertices = 8;
  for (GLenum mode : kModes) {
    SCOPED_TRACE(mode);
    glBegin(mode);
    std::size_t largest = 0;
    for (int i = 0; i < 1000; ++i) {
      glVertex2f(static_cast<float>(i % 13) * 0.1f - 0.6f, static_cast<float>(i % 7) * 0.1f);
      largest = std::max(largest, t.ctx.batch.size());
    }
    glEnd();
    if (mode == GL_POLYGON)
      EXPECT_EQ(largest, 1000u);
    else
      EXPECT_LE(largest, 11u);
  }
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
}

}  // namespace
}  // namespace softgl
