#pragma once
// Integer -> float conversions of GL 1.5 table 2.6, used for colours, normals
// and the integer forms of colour parameters (glLightiv, glMaterialiv, ...).
// Signed: c -> (2c + 1) / (2^b - 1), in [-1, 1]; unsigned: c -> c / (2^b - 1).
#include <concepts>
#include <limits>

namespace softgl::state {

template <std::signed_integral T>
constexpr float normalizeInt(T c) {
  constexpr double kDen = 2.0 * static_cast<double>(std::numeric_limits<T>::max()) + 1.0;
  return static_cast<float>((2.0 * static_cast<double>(c) + 1.0) / kDen);
}

template <std::unsigned_integral T>
constexpr float normalizeInt(T c) {
  constexpr double kDen = static_cast<double>(std::numeric_limits<T>::max());
  return static_cast<float>(static_cast<double>(c) / kDen);
}

// A colour or normal component of any command type: integers map as above,
// floating-point values pass through.
template <typename T>
constexpr float normalizeComponent(T v) {
  if constexpr (std::floating_point<T>) {
    return static_cast<float>(v);
  } else {
    return normalizeInt(v);
  }
}

}  // namespace softgl::state
