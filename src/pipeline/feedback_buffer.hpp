#pragma once
// The glFeedbackBuffer array as the feedback sink writes it (GL 1.5 §5.3).
#include <cstddef>

#include "raster/vertex.hpp"

namespace softgl::pipeline {

// What a feedback vertex holds (table 5.2), in GL_2D .. GL_4D_COLOR_TEXTURE order.
enum class FeedbackType : unsigned char { D2, D3, D3Color, D3ColorTexture, D4ColorTexture };

struct FeedbackBuffer {
  float* data = nullptr;
  std::size_t size = 0;   // values the caller's array holds
  std::size_t count = 0;  // values written or wanted; > size means overflow
  FeedbackType type = FeedbackType::D2;
  unsigned glType = 0x0600;  // the GLenum, for GL_FEEDBACK_BUFFER_TYPE (GL_2D)

  // Never writes past the end: values beyond it are only counted.
  void put(float v) {
    if (count < size) data[count] = v;
    ++count;
  }
};

// A window-space vertex as table 5.2 lists it: x, y, z (w), colour, texture
// coordinates of unit 0.
void putFeedbackVertex(FeedbackBuffer& fb, const raster::Vertex& v);

}  // namespace softgl::pipeline
