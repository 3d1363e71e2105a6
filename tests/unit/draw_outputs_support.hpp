#pragma once
// What a sequence of draws leaves in each render mode, for tests that compare two ways of
// drawing the same thing (batches in pieces, compiled display lists): the image, the feedback
// buffer (GL_4D_COLOR_TEXTURE) and the selection hits.
#include <cstdint>
#include <functional>
#include <initializer_list>
#include <ostream>
#include <vector>

#include <GL/gl.h>
#include <gtest/gtest.h>

namespace softgl::drawtest {

inline constexpr GLenum kModes[] = {GL_POINTS,        GL_LINES,          GL_LINE_STRIP,
                                    GL_LINE_LOOP,     GL_TRIANGLES,      GL_TRIANGLE_STRIP,
                                    GL_TRIANGLE_FAN,  GL_QUADS,          GL_QUAD_STRIP,
                                    GL_POLYGON};

// One primitive type under one of a test's configurations (its enum `Setup`).
template <class Setup>
struct ModeCase {
  GLenum mode;
  Setup setup;
};

template <class Setup>
void PrintTo(const ModeCase<Setup>& c, std::ostream* os) {
  *os << "mode " << c.mode << ", setup " << static_cast<int>(c.setup);
}

// Every primitive type under each configuration.
template <class Setup>
std::vector<ModeCase<Setup>> everyModeUnder(std::initializer_list<Setup> setups) {
  std::vector<ModeCase<Setup>> v;
  for (Setup s : setups)
    for (GLenum m : kModes) v.push_back({m, s});
  return v;
}

// A flush count no batch reaches: drawn whole.
inline constexpr uint32_t kUnsplit = 1u << 30;

// Depth-tested, cleared to a colour that no draw gives.
inline void clearWithDepthTest() {
  glEnable(GL_DEPTH_TEST);
  glClearColor(0.1f, 0.2f, 0.3f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

struct DrawOutputs {
  std::vector<uint8_t> image;
  std::vector<GLfloat> feedback;
  std::vector<GLuint> select;
  GLint feedbackCount = 0, hits = 0;
};

// Feedback of `draw` into out.feedback (a buffer of `size` values).
inline void captureFeedback(DrawOutputs& out, const std::function<void()>& draw,
                            std::size_t size = std::size_t{1} << 16) {
  out.feedback.assign(size, -1.0f);
  glFeedbackBuffer(static_cast<GLsizei>(out.feedback.size()), GL_4D_COLOR_TEXTURE,
                   out.feedback.data());
  glRenderMode(GL_FEEDBACK);
  draw();
  out.feedbackCount = glRenderMode(GL_RENDER);
}

// Selection hits of `draw` (which names its primitives itself) into out.select.
inline void captureSelect(DrawOutputs& out, const std::function<void()>& draw) {
  out.select.assign(256, 0xDEADBEEFu);
  glSelectBuffer(static_cast<GLsizei>(out.select.size()), out.select.data());
  glRenderMode(GL_SELECT);
  glInitNames();
  draw();
  out.hits = glRenderMode(GL_RENDER);
}

inline void expectSameOutputs(const DrawOutputs& a, const DrawOutputs& b) {
  EXPECT_EQ(a.image, b.image);
  ASSERT_EQ(a.feedbackCount, b.feedbackCount);
  EXPECT_EQ(a.feedback, b.feedback);
  ASSERT_EQ(a.hits, b.hits);
  EXPECT_EQ(a.select, b.select);
}

}  // namespace softgl::drawtest
