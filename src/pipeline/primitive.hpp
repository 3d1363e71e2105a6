#pragma once
#include <cstdint>

namespace softgl::pipeline {

// The ten GL primitive types, in GL_POINTS..GL_POLYGON order (enum value 0..9).
enum class Primitive : uint8_t {
  Points,
  Lines,
  LineLoop,
  LineStrip,
  Triangles,
  TriangleStrip,
  TriangleFan,
  Quads,
  QuadStrip,
  Polygon,
};

}  // namespace softgl::pipeline
