#include "raster/pixel_pack.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>

#include "raster/framebuffer_access.hpp"
#include "raster/pixel_element.hpp"

namespace softgl::raster {

namespace {

// Unsigned normalized: round(f * (2^bits - 1)) of f clamped to [0,1].
double toUnsigned(double f, int bits) {
  const double max = std::ldexp(1.0, bits) - 1.0;
  const double c = f > 0.0 ? (f < 1.0 ? f : 1.0) : 0.0;  // NaN -> 0
  return std::floor(c * max + 0.5);
}

// Signed normalized, the inverse of GL 1.5 table 2.6's f = (2c + 1) / (2^b - 1)
// rounded half up: c = floor((2^b - 1) f / 2); 1 -> 2^(b-1) - 1, 0 -> 0.
double toSigned(double f, int bits) {
  const double c = f > -1.0 ? (f < 1.0 ? f : 1.0) : (f <= -1.0 ? -1.0 : 0.0);  // NaN -> 0
  const double max = std::ldexp(1.0, bits - 1) - 1.0;
  // (2^b - 1) f is an exact integer for stored fixed-point values whose maximum
  // divides 2^b - 1 (b / 255 at 32 bits); the product in double may land an ulp
  // below it, where the floor would lose a unit: take the integer then.
  double u = (std::ldexp(1.0, bits) - 1.0) * c;
  const double n = std::nearbyint(u);
  if (std::abs(u - n) <= std::abs(u) * 0x1p-50) u = n;
  return std::clamp(std::floor(u / 2.0), -max - 1.0, max);
}

// The value a channel of `bits` bits read as float f stands for: k / (2^bits - 1)
// exactly for fixed-point channels (so that 32-bit types get k's bits
// replicated, GL 1.5 table 4.7), f itself for float channels (0: absent, 32).
double storedValue(float f, int bits) {
  if (bits <= 0 || bits > 16) return f;
  const double max = std::ldexp(1.0, bits) - 1.0;
  return std::nearbyint(static_cast<double>(f) * max) / max;
}

template <typename T>
void put(uint8_t* p, T v, bool swap) {
  storeElement<T>(p, v, swap);
}

// Stores n component values (normalized colour/depth, or stencil indices
// when index) as type t.
void storeComponents(const double* v, std::size_t n, PixelType t, bool index, bool swap,
                     uint8_t* out) {
  for (std::size_t i = 0; i < n; ++i) {
    const double f = v[i];
    // Indices convert as integers, masked to the type's width (§4.3.2).
    const auto idx = static_cast<int64_t>(f);
    switch (t) {
      case PixelType::UByte:
        put<uint8_t>(out + i, static_cast<uint8_t>(index ? idx : toUnsigned(f, 8)), swap);
        break;
      case PixelType::Byte:
        put<int8_t>(out + i, static_cast<int8_t>(index ? idx : toSigned(f, 8)), swap);
        break;
      case PixelType::UShort:
        put<uint16_t>(out + 2 * i, static_cast<uint16_t>(index ? idx : toUnsigned(f, 16)), swap);
        break;
      case PixelType::Short:
        put<int16_t>(out + 2 * i, static_cast<int16_t>(index ? idx : toSigned(f, 16)), swap);
        break;
      case PixelType::UInt:
        put<uint32_t>(out + 4 * i, static_cast<uint32_t>(index ? idx : toUnsigned(f, 32)), swap);
        break;
      case PixelType::Int:
        put<int32_t>(out + 4 * i, static_cast<int32_t>(index ? idx : toSigned(f, 32)), swap);
        break;
      default:
        put<float>(out + 4 * i, static_cast<float>(f), swap);
        break;
    }
  }
}

// One pixel's components (already in the format's order) as a packed element.
void storePacked(const double* v, PixelType t, bool swap, uint8_t* out) {
  const PackedLayout L = packedLayout(t);
  int total = 8 * L.bytes;
  uint32_t word = 0;
  int low = 0;
  for (int c = 0; c < L.count; ++c) {
    const int bits = L.bits[static_cast<std::size_t>(c)];
    const auto value = static_cast<uint32_t>(toUnsigned(v[c], bits));
    int shift = 0;
    if (L.reversed) {
      shift = low;
      low += bits;
    } else {
      total -= bits;
      shift = total;
    }
    word |= value << shift;
  }
  switch (L.bytes) {
    case 1:
      put<uint8_t>(out, static_cast<uint8_t>(word), swap);
      break;
    case 2:
      put<uint16_t>(out, static_cast<uint16_t>(word), swap);
      break;
    default:
      put<uint32_t>(out, word, swap);
      break;
  }
}

// The format's components of RGBA colour c, in memory order.
int colorComponents(PixelFormat f, const std::array<double, 4>& c, bool clamp, double* out) {
  const double r = c[0], g = c[1], b = c[2], a = c[3];
  auto lum = [&] {
    const double l = r + g + b;  // GL 1.5 §4.3.2: L = R + G + B, then clamped
    return clamp ? std::clamp(l, 0.0, 1.0) : l;
  };
  switch (f) {
    case PixelFormat::Red:
      out[0] = r;
      return 1;
    case PixelFormat::Green:
      out[0] = g;
      return 1;
    case PixelFormat::Blue:
      out[0] = b;
      return 1;
    case PixelFormat::Alpha:
      out[0] = a;
      return 1;
    case PixelFormat::RGB:
      out[0] = r, out[1] = g, out[2] = b;
      return 3;
    case PixelFormat::BGR:
      out[0] = b, out[1] = g, out[2] = r;
      return 3;
    case PixelFormat::BGRA:
      out[0] = b, out[1] = g, out[2] = r, out[3] = a;
      return 4;
    case PixelFormat::Luminance:
      out[0] = lum();
      return 1;
    case PixelFormat::LuminanceAlpha:
      out[0] = lum(), out[1] = a;
      return 2;
    default:
      out[0] = r, out[1] = g, out[2] = b, out[3] = a;
      return 4;
  }
}

// One row of RGBA pixels as format f, type t, at out, kPackChunk pixels at a
// time so that the scratch space does not follow the width.
void packColorRow(PixelFormat f, PixelType t, bool swap, int width, const double* rgba, bool clamp,
                  uint8_t* out) {
  const auto n = static_cast<std::size_t>(componentCount(f));
  const std::size_t pixel = pixelBytes(f, t);
  std::array<double, 4 * kPackChunk> values;
  for (int i0 = 0; i0 < width; i0 += kPackChunk) {
    const auto count = static_cast<std::size_t>(std::min(kPackChunk, width - i0));
    const double* in = rgba + 4 * static_cast<std::size_t>(i0);
    for (std::size_t i = 0; i < count; ++i) {
      std::array<double, 4> c{in[4 * i], in[4 * i + 1], in[4 * i + 2], in[4 * i + 3]};
      if (clamp)
        for (double& ch : c) ch = std::clamp(ch, 0.0, 1.0);  // NaN stays, toUnsigned makes it 0
      colorComponents(f, c, clamp, &values[i * n]);
    }
    uint8_t* at = out + static_cast<std::size_t>(i0) * pixel;
    if (isPackedType(t)) {
      for (std::size_t i = 0; i < count; ++i) storePacked(&values[i * n], t, swap, at + i * pixel);
    } else {
      storeComponents(values.data(), count * n, t, false, swap, at);
    }
  }
}

}  // namespace

int componentCount(PixelFormat f) {
  switch (f) {
    case PixelFormat::RGB:
    case PixelFormat::BGR:
      return 3;
    case PixelFormat::RGBA:
    case PixelFormat::BGRA:
      return 4;
    case PixelFormat::LuminanceAlpha:
      return 2;
    default:
      return 1;
  }
}

bool isPackedType(PixelType t) {
  return packedLayout(t).bytes != 0;
}
int packedComponents(PixelType t) {
  return packedLayout(t).count;
}

std::size_t pixelBytes(PixelFormat f, PixelType t) {
  if (isPackedType(t)) return elementBytes(t);
  return static_cast<std::size_t>(componentCount(f)) * elementBytes(t);
}

std::size_t rowStride(PixelFormat f, PixelType t, const PackLayout& layout, int width) {
  const std::size_t l = static_cast<std::size_t>(layout.rowLength > 0 ? layout.rowLength : width);
  return alignedRowBytes(l, pixelBytes(f, t), elementBytes(t),
                         static_cast<std::size_t>(layout.alignment));
}

void packColor(PixelFormat f, PixelType t, const PackLayout& layout, int w, int h, int d,
               const double* rgba, bool clamp, void* dest) {
  if (w <= 0 || h <= 0 || d <= 0 || !dest) return;
  const std::size_t stride = rowStride(f, t, layout, w);
  const std::size_t image =
      stride * static_cast<std::size_t>(layout.imageHeight > 0 ? layout.imageHeight : h);
  auto* base = static_cast<uint8_t*>(dest) + static_cast<std::size_t>(layout.skipImages) * image +
               static_cast<std::size_t>(layout.skipRows) * stride +
               static_cast<std::size_t>(layout.skipPixels) * pixelBytes(f, t);
  const bool clampAll = clamp || t != PixelType::Float;
  for (int z = 0; z < d; ++z)
    for (int row = 0; row < h; ++row) {
      packColorRow(
          f, t, layout.swapBytes, w, rgba, clampAll,
          base + static_cast<std::size_t>(z) * image + static_cast<std::size_t>(row) * stride);
      rgba += 4 * static_cast<std::size_t>(w);
    }
}

// glReadPixels goes row by row and, within a row, kPackChunk pixels at a
// time: its scratch memory is fixed whatever the width or the row length.
void readPixels(const Framebuffer& fb, const PixelRect& rect, PixelFormat format, PixelType type,
                const PackLayout& layout, bool clampColor, void* dest,
                const PixelTransfer* transfer) {
  if (rect.width <= 0 || rect.height <= 0 || !dest) return;
  const std::size_t stride = rowStride(format, type, layout, rect.width);
  const std::size_t pixel = pixelBytes(format, type);
  auto* base = static_cast<uint8_t*>(dest) + static_cast<std::size_t>(layout.skipRows) * stride +
               static_cast<std::size_t>(layout.skipPixels) * pixel;
  const bool colour = format != PixelFormat::Depth && format != PixelFormat::Stencil;
  // The colour conversion to fixed point clamps anyway; float output keeps
  // unclamped values only for unclamped float buffers.
  const bool clamp = clampColor || type != PixelType::Float;
  const bool index = format == PixelFormat::Stencil;
  const double depthScale = fb.depth.bits > 0 ? 1.0 / static_cast<double>(fb.depth.maxValue()) : 0;
  const bool transferred = colour && transfer && !transfer->colorIsIdentity();
  const ColorBuffer& cb = fb.readBuffer();
  const std::array<int, 4> bits{cb.redBits(), cb.greenBits(), cb.blueBits(), cb.alphaBits()};
  std::array<float, 4 * kPackChunk> rgba;
  std::array<double, 4 * kPackChunk> exact;
  std::array<double, kPackChunk> values;
  std::array<uint32_t, kPackChunk> indices;
  for (int row = 0; row < rect.height; ++row) {
    const int64_t y = int64_t{rect.y} + row;
    const bool rowInside = y >= 0 && y < fb.height();
    for (int i0 = 0; i0 < rect.width; i0 += kPackChunk) {
      const int count = std::min(kPackChunk, rect.width - i0);
      const auto n = static_cast<std::size_t>(count);
      uint8_t* out =
          base + static_cast<std::size_t>(row) * stride + static_cast<std::size_t>(i0) * pixel;
      if (colour) {
        for (int i = 0; i < count; ++i) {
          const int64_t x = int64_t{rect.x} + i0 + i;
          const bool inside = rowInside && x >= 0 && x < fb.width();
          // GL leaves pixels outside the window undefined; we write zero.
          const std::array<float, 4> c =
              inside ? readColor(fb, static_cast<int>(x), static_cast<int>(y))
                     : std::array<float, 4>{};
          std::copy(c.begin(), c.end(), &rgba[4 * static_cast<std::size_t>(i)]);
        }
        if (transferred) transferColor(*transfer, rgba.data(), n);
        for (std::size_t k = 0; k < 4 * n; ++k)
          exact[k] = transferred ? static_cast<double>(rgba[k]) : storedValue(rgba[k], bits[k % 4]);
        packColorRow(format, type, layout.swapBytes, count, exact.data(), clamp, out);
        continue;
      }
      for (int i = 0; i < count; ++i) {
        const int64_t x = int64_t{rect.x} + i0 + i;
        double& v = values[static_cast<std::size_t>(i)];
        v = 0.0;
        if (!rowInside || x < 0 || x >= fb.width()) continue;
        const std::size_t at = static_cast<std::size_t>(y) * static_cast<std::size_t>(fb.width()) +
                               static_cast<std::size_t>(x);
        if (index) {
          if (fb.stencil.values.size() > at) v = fb.stencil.values[at];
        } else if (fb.depth.values.size() > at) {
          v = fb.depth.values[at] * depthScale;
        }
      }
      if (transfer && index) {
        for (std::size_t i = 0; i < n; ++i) indices[i] = static_cast<uint32_t>(values[i]);
        transferIndex(*transfer, true, indices.data(), n);
        // Indices pack masked to the type's width: keep them as signed values
        // so that the conversion below wraps them, not saturates.
        for (std::size_t i = 0; i < n; ++i) values[i] = static_cast<int32_t>(indices[i]);
      } else if (transfer) {
        // Depth in double (32-bit buffers); clamped after scale and bias.
        for (std::size_t i = 0; i < n; ++i)
          values[i] = std::clamp(values[i] * static_cast<double>(transfer->depthScale) +
                                     static_cast<double>(transfer->depthBias),
                                 0.0, 1.0);
      }
      storeComponents(values.data(), n, type, index, layout.swapBytes, out);
    }
  }
}

void packBitmap(const uint8_t* bits, int width, int height, std::size_t srcRowBytes,
                const PackLayout& layout, uint8_t* dest) {
  const std::size_t l = static_cast<std::size_t>(layout.rowLength > 0 ? layout.rowLength : width);
  const std::size_t a = static_cast<std::size_t>(layout.alignment);
  const std::size_t k = (l + 7) / 8;
  const std::size_t stride = (k + a - 1) / a * a;
  for (int y = 0; y < height; ++y) {
    uint8_t* row = dest + (static_cast<std::size_t>(layout.skipRows + y)) * stride;
    const uint8_t* src = bits + static_cast<std::size_t>(y) * srcRowBytes;
    for (int x = 0; x < width; ++x) {
      const bool on = (src[x >> 3] >> (7 - (x & 7))) & 1;
      const std::size_t bit = static_cast<std::size_t>(layout.skipPixels + x);
      const int shift = layout.lsbFirst ? static_cast<int>(bit & 7) : 7 - static_cast<int>(bit & 7);
      const auto m = static_cast<uint8_t>(1u << shift);
      row[bit >> 3] = static_cast<uint8_t>(on ? (row[bit >> 3] | m) : (row[bit >> 3] & ~m));
    }
  }
}

}  // namespace softgl::raster
