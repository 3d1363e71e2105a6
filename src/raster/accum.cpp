// glAccum over the accumulation buffer (stored as float RGBA, bottom row
// first). Values are kept in [-1,1] at the precision the context asked for:
// after each operation a value is rounded to the nearest signed fixed-point
// step of `bits` bits (the snorm format Mesa's gallium drivers store).
#include "raster/accum.hpp"

#include <algorithm>
#include <cmath>

#include "raster/framebuffer_access.hpp"

namespace softgl::raster {
namespace {

struct Quantizer {
  float scale = 0;  // 2^(bits-1) - 1; 0: keep the float as is
  float operator()(float v) const {
    const float c = std::isnan(v) ? 0.0f : std::clamp(v, -1.0f, 1.0f);
    return scale > 0 ? std::nearbyint(c * scale) / scale : c;
  }
};

Quantizer quantizerFor(int bits) {
  if (bits <= 1 || bits >= 24) return {};  // a float holds 24 bits exactly
  return {static_cast<float>((1 << (bits - 1)) - 1)};
}

}  // namespace

void accumulate(Framebuffer& fb, const AccumRequest& req) {
  const RectI r = req.rect;
  if (r.w <= 0 || r.h <= 0 || fb.accum.bits <= 0) return;
  const std::size_t need =
      static_cast<std::size_t>(fb.width()) * static_cast<std::size_t>(fb.height()) * 4;
  if (fb.accum.values.size() < need) return;
  const Quantizer q = quantizerFor(fb.accum.bits);
  const float v = req.value;
  const ColorBuffer& src = fb.readBuffer(req.readBack);
  for (int y = r.y; y < r.y + r.h; ++y) {
    float* a = fb.accum.values.data() + (static_cast<std::ptrdiff_t>(y) * fb.width() + r.x) * 4;
    for (int x = r.x; x < r.x + r.w; ++x, a += 4) {
      switch (req.op) {
        case AccumOp::Accum:
        case AccumOp::Load: {
          if (src.base == nullptr) break;
          const std::array<float, 4> c = readColor(src, x, y);
          for (int k = 0; k < 4; ++k)
            a[k] = q((req.op == AccumOp::Accum ? a[k] : 0.0f) + c[static_cast<std::size_t>(k)] * v);
          break;
        }
        case AccumOp::Mult:
          for (int k = 0; k < 4; ++k) a[k] = q(a[k] * v);
          break;
        case AccumOp::Add:
          for (int k = 0; k < 4; ++k) a[k] = q(a[k] + v);
          break;
        case AccumOp::Return: {
          const std::array<float, 4> c{a[0] * v, a[1] * v, a[2] * v, a[3] * v};
          if (req.drawBuffers & kDrawFront) writeColor(fb.color, x, y, c, req.colorMask);
          if ((req.drawBuffers & kDrawBack) && fb.doubleBuffered())
            writeColor(fb.back, x, y, c, req.colorMask);
          break;
        }
      }
    }
  }
}

}  // namespace softgl::raster
