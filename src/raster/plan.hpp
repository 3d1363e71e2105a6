#pragma once
// The raster half of the validated plan: what the rasterizer and the fragment
// stages must do for the coming primitives. Built by state::validate() from
// GL state; the raster layer never sees GL enums. Only enabled stages appear.
#include <array>
#include <cstdint>

#include "raster/fragment_ops_plan.hpp"
#include "raster/texture_plan.hpp"

namespace softgl::raster {

struct RectI {
  int x = 0, y = 0, w = 0, h = 0;
};

struct FragmentPlan {
  bool scissorTest = false;
  RectI scissor;
  bool depthTest = false;
  CompareFunc depthFunc = CompareFunc::Less;
  bool depthWrite = true;  // glDepthMask; only matters when depthTest is on
  std::array<bool, 4> colorMask{true, true, true, true};
  // Colour sum (GL 1.5 §3.9): add the secondary colour (kSecondaryR..B,
  // interpolated) to the primary RGB and clamp to [0,1], before fog. On when
  // lighting with GL_SEPARATE_SPECULAR_COLOR (the only secondary source yet).
  bool colorSum = false;
  TexturePlan texture;  // sampling and environment per live unit (issue 4)
  FragmentOpsPlan ops;  // fog, alpha, stencil, blend, logic op, dither (issue 5)
};

struct PrimitivePlan {
  bool flatShade = false;   // varyings are taken from the first vertex passed, not interpolated
  bool perspective = true;  // perspective-correct varyings (GL_PERSPECTIVE_CORRECTION_HINT)
  float pointSize = 1;      // already clamped to the supported range
  bool pointSizePerVertex = false;  // distance attenuation: use Vertex::pointSize
  // Antialiased (coverage) rasterization of points, lines, polygons (GL 1.5 §3.3.2, 3.4.3).
  bool pointSmooth = false, lineSmooth = false, polygonSmooth = false;
  bool polygonSmoothExact = true;  // GL_POLYGON_SMOOTH_HINT: exact areas, or separable (FASTEST)
  float lineWidth = 1;             // already clamped to the supported range
  bool lineStipple = false;
  int lineStippleFactor = 1;  // 1..256
  uint16_t lineStipplePattern = 0xFFFF;
  bool polygonStipple = false;
  std::array<uint32_t, 32> polygonStipplePattern{};  // row y & 31, bit (x & 31), MSB = x 0
  int varyingCount = 4;  // leading varying slots to interpolate (colour = 4)
};

}  // namespace softgl::raster
