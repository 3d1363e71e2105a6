#pragma once
// Render mode, selection name stack and buffer, feedback buffer (GL 1.5 §5.2,
// §5.3, table 6.32).
#include <array>
#include <cstddef>

#include "pipeline/feedback_buffer.hpp"
#include "pipeline/select_hits.hpp"
#include "state/core/gl_types.hpp"

namespace softgl::state {

constexpr int kMaxNameStackDepth = 64;  // GL_MAX_NAME_STACK_DEPTH, as Mesa

struct SelectFeedbackState {
  GLenum renderMode = GL_RENDER;

  // Selection. `selectCount` counts every value a hit record wanted to write;
  // only those below `selectSize` are stored (overflow when it exceeds it).
  GLuint* selectBuffer = nullptr;
  std::size_t selectSize = 0;
  GLsizei selectSizeAsGiven = 0;  // GL_SELECTION_BUFFER_SIZE
  bool selectBufferSet = false;
  std::size_t selectCount = 0;
  GLint hits = 0;
  std::array<GLuint, kMaxNameStackDepth> names{};
  int nameDepth = 0;
  pipeline::SelectHits hit;

  // Feedback (the buffer counts overflow the same way).
  pipeline::FeedbackBuffer feedback;
  bool feedbackBufferSet = false;
};

}  // namespace softgl::state
