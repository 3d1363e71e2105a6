// Per-vertex fog coordinates and factors (see fog.hpp).
#include "pipeline/fog.hpp"

#include <algorithm>
#include <cmath>

namespace softgl::pipeline {

float fogFactor(const FogPlan& plan, float c) {
  switch (plan.mode) {
    case 0: {  // linear; start == end is undefined in GL: scale 1, as Mesa
      const float scale = plan.end != plan.start ? 1.0f / (plan.end - plan.start) : 1.0f;
      return (plan.end - c) * scale;
    }
    case 2: {
      const float dc = plan.density * c;
      return std::exp(-dc * dc);
    }
    default:
      return std::exp(-plan.density * c);
  }
}

void setFog(const FogPlan& plan, const VertexBatch& batch, ShadedVertices& sv) {
  const std::size_t n = sv.count;
  if (!plan.enabled) {
    for (std::size_t i = 0; i < n; ++i) sv.win[i].v[raster::kFog] = 0.0f;
    return;
  }
  const bool haveCoord = batch.fogCoord.size() == n;
  const bool haveEye = sv.eye.size() == n;
  for (std::size_t i = 0; i < n; ++i) {
    float c = 0.0f;
    if (plan.fromCoordinate)
      c = haveCoord ? batch.fogCoord[i] : 0.0f;
    else if (haveEye)
      c = static_cast<float>(std::fabs(sv.eye[i].z));
    if (plan.perVertexFactor) {
      const float f = fogFactor(plan, c);
      c = std::isnan(f) ? 0.0f : std::clamp(f, 0.0f, 1.0f);
    }
    sv.win[i].v[raster::kFog] = c;
  }
}

}  // namespace softgl::pipeline
