#pragma once
// Per-vertex results of the vertex stages for one batch, in structure-of-
// arrays form, reused between draws (vectors keep their capacity).
#include <array>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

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

struct ShadedVertices {
  std::vector<glm::dvec4> eye;                  // only when a stage needs eye coordinates
  std::vector<glm::dvec4> clip;                 // double: object coordinates up to 1e38 stay finite
  std::vector<std::array<double, 6>> userDist;  // eye-space plane distances (clipPlaneMask)
  std::vector<uint16_t> outcode;
  // Window position (valid when outcode == 0) and front varyings.
  std::vector<raster::Vertex> win;
  // Back-face colours for two-sided lighting.
  bool twoSided = false;
  std::vector<glm::vec4> backColor;
  std::vector<glm::vec3> backSecondary;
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
