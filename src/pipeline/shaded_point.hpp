#pragma once
// One vertex after the vertex stages, for the raster position (GL 1.5 §2.13).
#include <cstdint>

#include <glm/glm.hpp>

#include "raster/vertex.hpp"

namespace softgl::pipeline {

struct ShadedPoint {
  bool visible = false;  // inside the view volume and the enabled user clip planes
  uint16_t outcode = 0;  // the planes it is outside of (shaded_vertices.hpp)
  raster::Vertex win;    // window coordinates (when visible) and front varyings
  glm::dvec4 eye{0.0};   // eye coordinates
  glm::dvec4 clip{0.0};  // clip coordinates
};

}  // namespace softgl::pipeline
