#pragma once
// The memory form of one pixel-rectangle element (GL 1.5 tables 3.5, 3.8-3.11),
// shared by packing and unpacking so both read the same layout tables.
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "raster/pixel_pack.hpp"

namespace softgl::raster {

// A packed type's element: its size, component count and bit widths in
// component order; reversed = the first component in the least significant
// bits (the _REV types).
struct PackedLayout {
  int bytes = 0;
  int count = 0;
  std::array<int, 4> bits{};
  bool reversed = false;
};

PackedLayout packedLayout(PixelType t);
// Bytes of one element: a component, or a whole packed pixel.
std::size_t elementBytes(PixelType t);

// Bytes per row for `rowPixels` pixels of `pixelBytes` bytes made of
// `element`-byte elements, padded to `alignment` (GL 1.5 §3.6.4:
// a * ceil(s n l / a), no padding when s >= a).
inline std::size_t alignedRowBytes(std::size_t rowPixels, std::size_t pixelBytes,
                                   std::size_t element, std::size_t alignment) {
  const std::size_t bytes = rowPixels * pixelBytes;
  if (element >= alignment) return bytes;
  return (bytes + alignment - 1) / alignment * alignment;
}

// Loads/stores a T at p (any alignment), bytes reversed when swap.
template <typename T>
T loadElement(const uint8_t* p, bool swap) {
  uint8_t b[sizeof(T)];
  std::memcpy(b, p, sizeof(T));
  if (swap) std::reverse(b, b + sizeof(T));
  T v;
  std::memcpy(&v, b, sizeof(T));
  return v;
}
template <typename T>
void storeElement(uint8_t* p, T v, bool swap) {
  std::memcpy(p, &v, sizeof(T));
  if (swap && sizeof(T) > 1) std::reverse(p, p + sizeof(T));
}

}  // namespace softgl::raster
