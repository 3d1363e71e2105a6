#pragma once
// Clipping in homogeneous clip coordinates, before the divide, in double
// precision: Sutherland-Hodgman for polygons, parametric for lines.
// New vertices interpolate every varying (front and back colours, texture
// coordinates) linearly in clip space, as GL specifies.
//
// No guard band: x and y are clipped exactly to the view volume. The
// rasterizer only bounds fragments by the framebuffer and scissor, so a guard
// band would let triangles spill outside a viewport smaller than the window.
// Exact clipping also bounds window coordinates by the viewport, far inside
// the rasterizer's 8-subpixel-bit fixed-point range.
#include <array>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "raster/vertex.hpp"

namespace softgl::pipeline {

struct ClipVertex {
  glm::dvec4 clip;
  std::array<double, 6> userDist;              // eye-space distances to the user clip planes
  std::array<float, raster::kVaryingCount> v;  // front varyings
  glm::vec4 backColor;
  glm::vec3 backSecondary;
  bool edge;  // edge flag of the edge that starts at this vertex
};

// Clips the polygon in `poly` against the planes whose bits are set in `mask`
// (outcode bits, see shaded_vertices.hpp). The result replaces `poly`; it may
// be empty. `scratch` is reused storage. Edge flags follow Mesa: an edge
// created along a view-volume plane is not a boundary edge, one along a user
// clip plane is (so glPolygonMode(GL_LINE) outlines a user-clipped cut).
void clipPolygon(std::vector<ClipVertex>& poly, std::vector<ClipVertex>& scratch, uint16_t mask);

// Clips the segment a-b in place; returns false if nothing is left.
bool clipLine(ClipVertex& a, ClipVertex& b, uint16_t mask);

}  // namespace softgl::pipeline
