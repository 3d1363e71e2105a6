#pragma once
// The per-vertex half of fog (GL 1.5 §3.10): where the fog coordinate comes
// from and, with GL_FOG_HINT FASTEST, the per-vertex fog factor.
#include <cstdint>

namespace softgl::pipeline {

struct FogPlan {
  bool enabled = false;
  // GL_FOG_COORDINATE: the current/array fog coordinate; else the eye
  // distance, approximated by |z_eye| as GL 1.5 §3.10 allows (Mesa does so).
  bool fromCoordinate = false;
  // true: the kFog varying carries the factor f (evaluated per vertex);
  // false: it carries the coordinate c (f is evaluated per fragment).
  bool perVertexFactor = false;
  uint8_t mode = 1;  // raster::FogMode: 0 linear, 1 exp, 2 exp2
  float start = 0, end = 1, density = 1;
};

}  // namespace softgl::pipeline
