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
constexpr int kSubpixelHalf = kSubpixelOne / 2;  // a pixel centre's offset

// The nearest integer to v, ties to even: nearbyint in the default rounding
// mode. Below 2^51, adding 1.5 * 2^52 leaves no fraction bits, so the
// addition itself rounds, inline (nearbyint is a library call).
inline double roundToIntegral(double v) {
  constexpr double kShift = 6755399441055744.0;
  if (std::fabs(v) < 2251799813685248.0) return (v + kShift) - kShift;
  return std::nearbyint(v);
}

// A window coordinate on the subpixel grid, in pixels.
inline double snapToSubpixel(float v) {
  return roundToIntegral(static_cast<double>(v) * kSubpixelOne) / kSubpixelOne;
}

}  // namespace softgl::raster
