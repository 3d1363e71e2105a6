// Single-pixel framebuffer access (see framebuffer_access.hpp).
#include "raster/framebuffer_access.hpp"

#include "raster/color_format.hpp"

namespace softgl::raster {

std::array<float, 4> readColor(const Framebuffer& fb, int x, int y) {
  return readColor(fb.readBuffer(), x, y);
}

void writeColor(Framebuffer& fb, int x, int y, const std::array<float, 4>& c,
                const std::array<bool, 4>& mask) {
  writeColor(fb.color, x, y, c, mask);
}

std::array<float, 4> readColor(const ColorBuffer& cb, int x, int y) {
  return withFormat(cb.format, [&](auto f) {
    constexpr ColorFormat F = decltype(f)::value;
    return loadPixel<F>(pixelRow(cb, y) + static_cast<std::ptrdiff_t>(x) * bytesPerPixel(F));
  });
}

void writeColor(const ColorBuffer& cb, int x, int y, const std::array<float, 4>& c,
                const std::array<bool, 4>& mask) {
  const unsigned m =
      (mask[0] ? 1u : 0u) | (mask[1] ? 2u : 0u) | (mask[2] ? 4u : 0u) | (mask[3] ? 8u : 0u);
  withFormat(cb.format, [&](auto f) {
    constexpr ColorFormat F = decltype(f)::value;
    uint8_t* p = pixelRow(cb, y) + static_cast<std::ptrdiff_t>(x) * bytesPerPixel(F);
    using Store = void (*)(uint8_t*, float, float, float, float);
    const Store store = withMask(m, [&](auto mk) -> Store {
      constexpr unsigned M = decltype(mk)::value;
      if (cb.clampFloat) return &storePixel<F, M, true>;
      return &storePixel<F, M, false>;
    });
    store(p, c[0], c[1], c[2], c[3]);
  });
}

uint32_t readDepthRaw(const Framebuffer& fb, int x, int y) {
  if (fb.depth.bits == 0 || fb.depth.values.empty()) return 0;
  return fb.depth.values[static_cast<std::size_t>(y) * static_cast<std::size_t>(fb.width()) +
                         static_cast<std::size_t>(x)];
}

float readDepth(const Framebuffer& fb, int x, int y) {
  if (fb.depth.bits == 0) return 0.0f;
  return static_cast<float>(static_cast<double>(readDepthRaw(fb, x, y)) /
                            static_cast<double>(fb.depth.maxValue()));
}

}  // namespace softgl::raster
