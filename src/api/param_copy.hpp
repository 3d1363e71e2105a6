#pragma once
// Vector parameters are read at call time (display lists store values, never
// the caller's pointer). `count` comes from the pname; unused slots are zero.
#include <algorithm>
#include <array>

namespace softgl::api {

template <typename T, std::size_t N = 4>
std::array<T, N> copyParams(const T* params, int count) {
  std::array<T, N> out{};
  if (params && count > 0)
    std::copy(params, params + std::min<std::size_t>(static_cast<std::size_t>(count), N),
              out.begin());
  return out;
}

}  // namespace softgl::api
