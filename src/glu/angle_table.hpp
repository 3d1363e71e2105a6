#pragma once
// Sines and cosines of evenly spaced angles, in single precision as the
// classic libGLU keeps them (so vertices round the same way).
#include <algorithm>
#include <array>
#include <cmath>

namespace softgl::glu {

// The classic libGLU keeps at most 239 slices (and stacks, for spheres);
// larger counts are clamped, so the same call draws the same mesh.
inline constexpr int kMaxDivisions = 239;

inline int clampDivisions(int n) {
  return std::min(n, kMaxDivisions);
}

struct AngleTable {
  std::array<float, kMaxDivisions + 1> sin{};
  std::array<float, kMaxDivisions + 1> cos{};

  // Entry k holds scale * (sin, cos) of start + range * (k + offset) / count
  // radians, k in [0, count] (the expression the classic libGLU evaluates).
  static AngleTable evenly(int count, double start, double range, double offset = 0.0,
                           double scale = 1.0) {
    AngleTable t;
    for (int k = 0; k <= count; ++k) {
      const auto angle = static_cast<float>(start + range * (k + offset) / count);
      t.sin[k] = static_cast<float>(scale * std::sin(static_cast<double>(angle)));
      t.cos[k] = static_cast<float>(scale * std::cos(static_cast<double>(angle)));
    }
    return t;
  }

  // Closes a full turn: entry count repeats entry 0 exactly.
  AngleTable& closed(int count) {
    sin[count] = sin[0];
    cos[count] = cos[0];
    return *this;
  }

  AngleTable negated() const {
    AngleTable t;
    for (std::size_t k = 0; k < sin.size(); ++k) {
      t.sin[k] = -sin[k];
      t.cos[k] = -cos[k];
    }
    return t;
  }
};

}  // namespace softgl::glu
