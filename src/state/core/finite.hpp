#pragma once
// Finite-ness checks for the matrices state code inverts.
#include <cmath>

#include <glm/glm.hpp>

namespace softgl::state {

template <glm::length_t C, glm::length_t R>
bool allFinite(const glm::mat<C, R, double>& m) {
  for (glm::length_t c = 0; c < C; ++c)
    for (glm::length_t r = 0; r < R; ++r)
      if (!std::isfinite(m[c][r])) return false;
  return true;
}

}  // namespace softgl::state
