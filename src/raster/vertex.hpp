#pragma once
// A vertex as the rasterizer sees it: window coordinates plus the varyings
// that the fragment stages read. Produced by the pipeline after clipping,
// perspective division and the viewport transform.
#include <array>
#include <cmath>
#include <cstdint>

namespace softgl::raster {

// Varying slots. Only the slots the fragment plan reads are interpolated.
enum Varying : int {
  kColorR = 0,  // primary colour, RGBA, [0,1] after lighting clamp
  kColorG,
  kColorB,
  kColorA,
  kSecondaryR,  // secondary colour (separate specular), RGB (later issues)
  kSecondaryG,
  kSecondaryB,
  kFog,        // fog coordinate (later issue)
  kTexCoord0,  // 4 units x (s,t,r,q) (texture issue)
  kVaryingCount = kTexCoord0 + 4 * 4,
};

struct Vertex {
  float x = 0, y = 0;  // window coordinates, pixel centres at half-integers
  float z = 0;         // window depth in [0,1] (after glDepthRange)
  float invW = 1;      // 1/w_clip, for perspective-correct interpolation
  // Derived point size (GL 1.4 point parameters), read only when
  // PrimitivePlan::pointSizePerVertex.
  float pointSize = 1;
  std::array<float, kVaryingCount> v{};
};

// Window position and depth finite, and 1/w too where the primitive
// interpolates with it (not points): anything else is not rasterized.
inline bool finiteVertex(const Vertex& v, bool withInvW = true) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z) &&
         (!withInvW || std::isfinite(v.invW));
}

}  // namespace softgl::raster
