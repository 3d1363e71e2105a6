#include "raster/pixel_transfer.hpp"

#include <algorithm>
#include <cmath>

namespace softgl::raster {

namespace {

// The entry of a colour map for c in [0,1] (NaN as 0).
float lookupColor(const std::vector<float>& map, float c) {
  const float clamped = c > 0.0f ? (c < 1.0f ? c : 1.0f) : 0.0f;
  const auto last = static_cast<float>(map.size() - 1);
  return map[static_cast<std::size_t>(std::lround(clamped * last))];
}

// The entry of an index map: the index masked by size - 1 (sizes are powers
// of two), the entry truncated to an integer.
uint32_t lookupIndex(const std::vector<float>& map, uint32_t index) {
  const float v = map[index & static_cast<uint32_t>(map.size() - 1)];
  return std::isfinite(v) && std::fabs(v) < 2147483648.0f
             ? static_cast<uint32_t>(static_cast<int64_t>(v))
             : 0u;
}

}  // namespace

bool PixelTransfer::colorIsIdentity() const {
  return !mapColor && scale == std::array<float, 4>{1.0f, 1.0f, 1.0f, 1.0f} &&
         bias == std::array<float, 4>{};
}

void transferColor(const PixelTransfer& t, float* rgba, std::size_t pixels) {
  for (std::size_t i = 0; i < pixels; ++i)
    for (std::size_t c = 0; c < 4; ++c) rgba[4 * i + c] = rgba[4 * i + c] * t.scale[c] + t.bias[c];
  if (!t.mapColor) return;
  for (std::size_t c = 0; c < 4; ++c) {
    const std::vector<float>& map = t.maps[static_cast<std::size_t>(PixelMapId::RToR) + c];
    for (std::size_t i = 0; i < pixels; ++i) rgba[4 * i + c] = lookupColor(map, rgba[4 * i + c]);
  }
}

void transferDepth(const PixelTransfer& t, float* depth, std::size_t count) {
  if (t.depthScale == 1.0f && t.depthBias == 0.0f) return;
  for (std::size_t i = 0; i < count; ++i) depth[i] = depth[i] * t.depthScale + t.depthBias;
}

void transferIndex(const PixelTransfer& t, bool stencil, uint32_t* index, std::size_t count) {
  // Shifts of 32 or more leave nothing (GL's fixed-point index has no
  // fraction bits here); arithmetic wraps modulo 2^32 like the final mask.
  const int shift = t.indexShift;
  const auto offset = static_cast<uint32_t>(t.indexOffset);
  for (std::size_t i = 0; i < count; ++i) {
    uint32_t v = index[i];
    if (shift > 0) {
      v = shift < 32 ? v << shift : 0u;
    } else if (shift < 0) {
      // Indices are signed: shift right arithmetically.
      const auto s = static_cast<int64_t>(static_cast<int32_t>(v));
      v = static_cast<uint32_t>(-shift < 32 ? s >> -shift : (s < 0 ? -1 : 0));
    }
    index[i] = v + offset;
  }
  if (!stencil || !t.mapStencil) return;
  const std::vector<float>& map = t.map(PixelMapId::SToS);
  for (std::size_t i = 0; i < count; ++i) index[i] = lookupIndex(map, index[i]);
}

void indexToRgba(const PixelTransfer& t, const uint32_t* index, std::size_t count, float* rgba) {
  for (std::size_t c = 0; c < 4; ++c) {
    const std::vector<float>& map = t.maps[static_cast<std::size_t>(PixelMapId::IToR) + c];
    const auto mask = static_cast<uint32_t>(map.size() - 1);
    for (std::size_t i = 0; i < count; ++i) rgba[4 * i + c] = map[index[i] & mask];
  }
}

void colorIndexToRgba(const PixelTransfer& t, uint32_t* index, std::size_t count, float* rgba) {
  transferIndex(t, false, index, count);
  indexToRgba(t, index, count, rgba);
}

}  // namespace softgl::raster
