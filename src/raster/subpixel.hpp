#pragma once
// The subpixel grid of window positions (GL_SUBPIXEL_BITS): triangles and
// aliased points take their vertices at the nearest 1/256 pixel, as Mesa's
// drivers do. Single-precision clip coordinates put a vertex that is exactly
// on a pixel boundary in real arithmetic a few ulps off it; snapping puts it
// back, so floor() and the edge tie rules see the intended position.
#include <cmath>

namespace softgl::raster {

constexpr int kSubpixelBits = 8;
constexpr int kSubpixelOne = 1 << kSubpixelBits;

// A window coordinate on the subpixel grid, in pixels.
inline double snapToSubpixel(float v) {
  return std::nearbyint(static_cast<double>(v) * kSubpixelOne) / kSubpixelOne;
}

}  // namespace softgl::raster
