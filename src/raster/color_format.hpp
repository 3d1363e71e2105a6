#pragma once
// Per-format pixel stores and loads, as templates so span loops compile to
// straight-line code for the one format the drawable has.
#include <array>
#include <cstdint>
#include <cstring>
#include <type_traits>
#include <utility>

#include "raster/framebuffer.hpp"

namespace softgl::raster {

// [0,1] clamp that maps NaN to 0 (a NaN colour must never become garbage).
inline float clamp01(float c) {
  return c > 0.0f ? (c < 1.0f ? c : 1.0f) : 0.0f;
}

// Round-to-nearest conversion of a [0,1] float to an unsigned n-bit channel.
template <int Max>
inline uint32_t toUnorm(float c) {
  return static_cast<uint32_t>(clamp01(c) * static_cast<float>(Max) + 0.5f);
}

constexpr int bytesPerPixel(ColorFormat f) {
  switch (f) {
    case ColorFormat::RGBA8:
    case ColorFormat::BGRA8:
    case ColorFormat::ARGB8:
      return 4;
    case ColorFormat::RGB8:
    case ColorFormat::BGR8:
      return 3;
    case ColorFormat::RGB565:
      return 2;
    case ColorFormat::RGBA32F:
      return 16;
  }
  return 4;
}

// Byte offset of channel R,G,B,A inside a pixel of an 8-bit-per-channel
// format; -1 where the format has no such channel.
constexpr std::array<int, 4> byteOffsets(ColorFormat f) {
  switch (f) {
    case ColorFormat::RGBA8:
      return {0, 1, 2, 3};
    case ColorFormat::BGRA8:
      return {2, 1, 0, 3};
    case ColorFormat::ARGB8:
      return {1, 2, 3, 0};
    case ColorFormat::RGB8:
      return {0, 1, 2, -1};
    case ColorFormat::BGR8:
      return {2, 1, 0, -1};
    default:
      return {-1, -1, -1, -1};
  }
}

constexpr bool isByteFormat(ColorFormat f) {
  return f != ColorFormat::RGB565 && f != ColorFormat::RGBA32F;
}

// Writes the channels selected by Mask (bit i = channel i, R..A) of colour c.
// Clamp only matters for RGBA32F (OSMesaColorClamp); fixed-point formats
// always clamp.
template <ColorFormat F, unsigned Mask, bool Clamp>
inline void storePixel(uint8_t* p, float r, float g, float b, float a) {
  const float c[4] = {r, g, b, a};
  if constexpr (isByteFormat(F)) {
    constexpr auto off = byteOffsets(F);
    for (int i = 0; i < 4; ++i)
      if ((Mask >> i) & 1u)
        if (off[i] >= 0) p[off[i]] = static_cast<uint8_t>(toUnorm<255>(c[i]));
  } else if constexpr (F == ColorFormat::RGB565) {
    constexpr uint16_t keep = static_cast<uint16_t>(
        ((Mask & 1u) ? 0 : 0xF800u) | ((Mask & 2u) ? 0 : 0x07E0u) | ((Mask & 4u) ? 0 : 0x001Fu));
    uint16_t v = 0;
    if constexpr (keep != 0) std::memcpy(&v, p, 2);
    v = static_cast<uint16_t>(v & keep);
    if constexpr ((Mask & 1u) != 0) v = static_cast<uint16_t>(v | (toUnorm<31>(r) << 11));
    if constexpr ((Mask & 2u) != 0) v = static_cast<uint16_t>(v | (toUnorm<63>(g) << 5));
    if constexpr ((Mask & 4u) != 0) v = static_cast<uint16_t>(v | toUnorm<31>(b));
    std::memcpy(p, &v, 2);
  } else {
    for (int i = 0; i < 4; ++i) {
      if ((Mask >> i) & 1u) {
        const float v = Clamp ? clamp01(c[i]) : c[i];
        std::memcpy(p + 4 * i, &v, 4);
      }
    }
  }
}

template <ColorFormat F>
inline std::array<float, 4> loadPixel(const uint8_t* p) {
  if constexpr (isByteFormat(F)) {
    constexpr auto off = byteOffsets(F);
    std::array<float, 4> c{};
    for (int i = 0; i < 4; ++i) c[i] = off[i] >= 0 ? static_cast<float>(p[off[i]]) / 255.0f : 1.0f;
    return c;
  } else if constexpr (F == ColorFormat::RGB565) {
    uint16_t v = 0;
    std::memcpy(&v, p, 2);
    return {static_cast<float>(v >> 11) / 31.0f, static_cast<float>((v >> 5) & 63u) / 63.0f,
            static_cast<float>(v & 31u) / 31.0f, 1.0f};
  } else {
    std::array<float, 4> c{};
    std::memcpy(c.data(), p, 16);
    return c;
  }
}

// Calls fn(std::integral_constant<ColorFormat, F>{}) for the runtime format f,
// so callers can reach the templates above without a switch of their own.
template <class Fn>
decltype(auto) withFormat(ColorFormat f, Fn&& fn) {
  using E = ColorFormat;
  switch (f) {
    case E::BGRA8:
      return fn(std::integral_constant<E, E::BGRA8>{});
    case E::ARGB8:
      return fn(std::integral_constant<E, E::ARGB8>{});
    case E::RGB8:
      return fn(std::integral_constant<E, E::RGB8>{});
    case E::BGR8:
      return fn(std::integral_constant<E, E::BGR8>{});
    case E::RGB565:
      return fn(std::integral_constant<E, E::RGB565>{});
    case E::RGBA32F:
      return fn(std::integral_constant<E, E::RGBA32F>{});
    case E::RGBA8:
      break;
  }
  return fn(std::integral_constant<E, E::RGBA8>{});
}

// Runtime colour-mask dispatch: returns fn(std::integral_constant<unsigned, M>{})
// for M == mask & 15. The result type must be default-constructible (it is a
// function pointer for the span stage selection).
template <class Fn, unsigned... M>
auto withMaskImpl(unsigned mask, Fn&& fn, std::integer_sequence<unsigned, M...>) {
  decltype(fn(std::integral_constant<unsigned, 15u>{})) result{};
  (void)((mask == M ? (result = fn(std::integral_constant<unsigned, M>{}), true) : false) || ...);
  return result;
}
template <class Fn>
auto withMask(unsigned mask, Fn&& fn) {
  return withMaskImpl(mask & 15u, fn, std::make_integer_sequence<unsigned, 16>{});
}

}  // namespace softgl::raster
