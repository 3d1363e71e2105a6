// glClear: colour (per-channel mask), depth (depth mask), stencil (write
// mask) and accumulation buffers, limited to the scissor box when enabled.
#include <algorithm>
#include <cstring>

#include "raster/color_format.hpp"
#include "raster/framebuffer_access.hpp"
#include "raster/rasterizer.hpp"

namespace softgl::raster {
namespace {

RectI clearRect(const Framebuffer& fb, const ClearRequest& req) {
  int x0 = 0, y0 = 0, x1 = std::max(fb.width(), 0), y1 = std::max(fb.height(), 0);
  if (req.scissorTest) {
    x0 = std::max<int64_t>(x0, req.scissor.x);
    y0 = std::max<int64_t>(y0, req.scissor.y);
    x1 = static_cast<int>(std::min<int64_t>(x1, int64_t{req.scissor.x} + req.scissor.w));
    y1 = static_cast<int>(std::min<int64_t>(y1, int64_t{req.scissor.y} + req.scissor.h));
  }
  return {x0, y0, std::max(x1 - x0, 0), std::max(y1 - y0, 0)};
}

// One value of Unit bytes repeated: built once into a block of whole values, then stored a
// block at a time. A copy of a fixed size becomes wide vector stores, so a row costs a few
// instructions per block instead of a loop per pixel.
template <std::size_t Unit>
class RepeatedValue {
 public:
  explicit RepeatedValue(const void* value) {
    for (std::size_t k = 0; k < kUnits; ++k) std::memcpy(block_ + k * Unit, value, Unit);
  }
  void fill(void* dst, std::size_t count) const {
    auto* p = static_cast<uint8_t*>(dst);
    for (; count >= kUnits; count -= kUnits, p += sizeof block_) std::memcpy(p, block_, sizeof block_);
    std::memcpy(p, block_, count * Unit);
  }

 private:
  // 64 bytes where the value divides it (1, 2, 4, 8, 16 bytes), else 16 values.
  static constexpr std::size_t kUnits = 64 % Unit == 0 ? 64 / Unit : 16;
  uint8_t block_[kUnits * Unit];
};

template <ColorFormat F, unsigned Mask, bool Clamp>
void clearColorRows(ColorBuffer& cb, const RectI& r, const std::array<float, 4>& c) {
  constexpr int bpp = bytesPerPixel(F);
  if constexpr (Mask == 15u) {
    // Every channel written: the pixel is built once and repeated.
    uint8_t px[bpp] = {};
    storePixel<F, Mask, Clamp>(px, c[0], c[1], c[2], c[3]);
    const RepeatedValue<bpp> value(px);
    for (int y = r.y; y < r.y + r.h; ++y)
      value.fill(pixelRow(cb, y) + static_cast<std::ptrdiff_t>(r.x) * bpp,
                 static_cast<std::size_t>(r.w));
  } else {
    for (int y = r.y; y < r.y + r.h; ++y) {
      uint8_t* p = pixelRow(cb, y) + static_cast<std::ptrdiff_t>(r.x) * bpp;
      for (int x = 0; x < r.w; ++x, p += bpp) storePixel<F, Mask, Clamp>(p, c[0], c[1], c[2], c[3]);
    }
  }
}

void clearColor(ColorBuffer& cb, const RectI& r, const ClearRequest& req) {
  unsigned m = 0;
  for (unsigned i = 0; i < 4; ++i)
    if (req.colorMask[i]) m |= 1u << i;
  if (cb.alphaBits() == 0) m = (m & 7u) ? (m | 8u) : 0u;
  if (m == 0 || cb.base == nullptr) return;
  withFormat(cb.format, [&](auto f) {
    constexpr ColorFormat F = decltype(f)::value;
    using Fill = void (*)(ColorBuffer&, const RectI&, const std::array<float, 4>&);
    const Fill fill = withMask(m, [&](auto mk) -> Fill {
      constexpr unsigned M = decltype(mk)::value;
      if (F == ColorFormat::RGBA32F && !cb.clampFloat) return &clearColorRows<F, M, false>;
      return &clearColorRows<F, M, true>;
    });
    fill(cb, r, req.colorValue);
  });
}

// Sets the rectangle of a buffer of Comps values of T a pixel (rows of `width` pixels, bottom
// row first); a rectangle of whole rows is one run.
template <int Comps, class T>
void fillRect(std::vector<T>& buf, int width, const RectI& r, const T* value) {
  const RepeatedValue<Comps * sizeof(T)> repeated(value);
  const auto rowValues = static_cast<std::ptrdiff_t>(width) * Comps;
  T* first = buf.data() + static_cast<std::ptrdiff_t>(r.y) * rowValues + std::ptrdiff_t{r.x} * Comps;
  if (r.x == 0 && r.w == width) {
    repeated.fill(first, static_cast<std::size_t>(r.w) * static_cast<std::size_t>(r.h));
    return;
  }
  for (int y = 0; y < r.h; ++y) repeated.fill(first + y * rowValues, static_cast<std::size_t>(r.w));
}

bool sized(std::size_t have, const Framebuffer& fb, int comps) {
  return have >= static_cast<std::size_t>(fb.width()) * static_cast<std::size_t>(fb.height()) *
                     static_cast<std::size_t>(comps);
}

}  // namespace

void clear(Framebuffer& fb, const ClearRequest& req) {
  const RectI r = clearRect(fb, req);
  if (r.w <= 0 || r.h <= 0) return;
  if (req.color && (req.drawBuffers & kDrawFront)) clearColor(fb.color, r, req);
  if (req.color && (req.drawBuffers & kDrawBack)) clearColor(fb.back, r, req);
  if (req.depth && req.depthWrite && fb.depth.bits > 0 && sized(fb.depth.values.size(), fb, 1)) {
    const uint32_t z = quantizeDepth(req.depthValue, fb.depth.maxValue());
    fillRect<1>(fb.depth.values, fb.width(), r, &z);
  }
  if (req.stencil && fb.stencil.bits > 0 && sized(fb.stencil.values.size(), fb, 1)) {
    const uint32_t bitsMask = fb.stencil.bits >= 8 ? 0xFFu : ((1u << fb.stencil.bits) - 1u);
    const auto mask = static_cast<uint8_t>(req.stencilWriteMask & bitsMask);
    const auto value = static_cast<uint8_t>(req.stencilValue & mask);
    if (mask == bitsMask) {
      fillRect<1>(fb.stencil.values, fb.width(), r, &value);
    } else if (mask != 0) {
      for (int y = r.y; y < r.y + r.h; ++y) {
        uint8_t* p = fb.stencil.values.data() + static_cast<std::ptrdiff_t>(y) * fb.width() + r.x;
        for (int x = 0; x < r.w; ++x) p[x] = static_cast<uint8_t>((p[x] & ~mask) | value);
      }
    }
  }
  if (req.accum && fb.accum.bits > 0 && sized(fb.accum.values.size(), fb, 4))
    fillRect<4>(fb.accum.values, fb.width(), r, req.accumValue.data());
}

}  // namespace softgl::raster
