#pragma once
// Per-vertex results of the vertex stages for one batch, reused between draws
// (nothing is allocated once the largest batch has been seen). Clip
// coordinates are kept one array per component for the four-wide stages.
#include <array>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "pipeline/scratch_array.hpp"
#include "raster/vertex.hpp"

namespace softgl::pipeline {

// Outcode bits: one per clip plane the vertex is outside of.
// Bits 0-5: -w<=x, x<=w, -w<=y, y<=w, -w<=z, z<=w; bit 6: w >= kMinClipW;
// bits 8-13: user clip planes 0-5; bit 15: a non-finite coordinate.
constexpr uint16_t kOutFrustumMask = 0x7F;
constexpr int kOutUserShift = 8;
constexpr uint16_t kOutInvalid = 0x8000;
constexpr int kFrustumPlaneCount = 7;
// Smallest w kept by clipping: w <= 0 never reaches the perspective divide.
// Any positive value works because clipped vertices satisfy |x|,|y|,|z| <= w.
constexpr double kMinClipW = 1e-200;

// One face's lit colours of a vertex, clamped to [0,1]: the primary colour,
// then the secondary (the specular term when separate, else 0) and a spare
// fourth float, laid out as a raster::Vertex's colour varyings are.
struct LitColor {
  glm::vec4 primary;
  glm::vec4 secondary;
};

// [0] front, [1] back (back only with two-sided lighting).
struct LitColors {
  ScratchArray<LitColor> face[2];
};

struct ShadedVertices {
  std::size_t count = 0;
  // Clip coordinates in float (x, y, z, w arrays). When a vertex of the batch
  // overflows float, or the plan asks for double precision, `clipDouble`
  // holds every vertex's clip coordinates instead (object coordinates up to
  // 1e38 stay finite there).
  SoaArrays<float, 4> clipFloat;
  bool useClipDouble = false;
  std::vector<glm::dvec4> clipDouble;
  std::vector<glm::dvec4> eye;                  // only when a stage reads eye coordinates
  std::vector<std::array<double, 6>> userDist;  // eye-space plane distances (clipPlaneMask)
  ScratchArray<uint16_t> outcode;
  // Window position (valid when outcode == 0) and front varyings.
  ScratchArray<raster::Vertex> win;
  // With two-sided lighting lit.face[1] holds the back-face colours that
  // back-facing polygons take (the front ones are in win).
  bool twoSided = false;
  LitColors lit;

  glm::dvec4 clip(std::size_t i) const {
    if (useClipDouble) return clipDouble[i];
    return {clipFloat[0][i], clipFloat[1][i], clipFloat[2][i], clipFloat[3][i]};
  }
  double clipW(std::size_t i) const {
    return useClipDouble ? clipDouble[i].w : double{clipFloat[3][i]};
  }
};

// Primary (RGBA) and secondary (RGB) colour varyings of a vertex.
inline void setColors(raster::Vertex& v, const glm::vec4& c, const glm::vec3& s) {
  v.v[raster::kColorR] = c.r;
  v.v[raster::kColorG] = c.g;
  v.v[raster::kColorB] = c.b;
  v.v[raster::kColorA] = c.a;
  v.v[raster::kSecondaryR] = s.r;
  v.v[raster::kSecondaryG] = s.g;
  v.v[raster::kSecondaryB] = s.b;
}

}  // namespace softgl::pipeline
