#include "raster/pixel_unpack.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <type_traits>
#include <vector>

#include "raster/pixel_element.hpp"

namespace softgl::raster {

namespace {

constexpr std::size_t kSaturated = std::numeric_limits<std::size_t>::max();

// Saturating a * b + c: an absurd layout gives an extent no buffer has.
std::size_t mulAdd(std::size_t a, std::size_t b, std::size_t c) {
  std::size_t p = 0, r = 0;
  if (__builtin_mul_overflow(a, b, &p) || __builtin_add_overflow(p, c, &r)) return kSaturated;
  return r;
}

std::size_t size(int v) {
  return v > 0 ? static_cast<std::size_t>(v) : 0;
}

// Where the rectangle's rows and images start, in bytes.
struct Strides {
  std::size_t pixel = 0, row = 0, image = 0, first = 0;
};

Strides strides(PixelFormat f, PixelType t, const UnpackLayout& l, int w, int h) {
  Strides s;
  s.pixel = pixelBytes(f, t);
  const std::size_t rowPixels = l.rowLength > 0 ? size(l.rowLength) : size(w);
  s.row = alignedRowBytes(rowPixels, s.pixel, elementBytes(t), size(l.alignment));
  s.image = mulAdd(s.row, l.imageHeight > 0 ? size(l.imageHeight) : size(h), 0);
  s.first = mulAdd(size(l.skipImages), s.image,
                   mulAdd(size(l.skipRows), s.row, mulAdd(size(l.skipPixels), s.pixel, 0)));
  return s;
}

// Bytes from one bitmap row to the next (a row holds rowLength or w bits).
std::size_t bitmapStride(const UnpackLayout& l, int w) {
  const std::size_t rowBits = l.rowLength > 0 ? size(l.rowLength) : size(w);
  return alignedRowBytes((rowBits + 7) / 8, 1, 1, size(l.alignment));
}

const uint8_t* rowAt(const void* data, const Strides& s, int image, int row) {
  return static_cast<const uint8_t*>(data) + s.first + static_cast<std::size_t>(image) * s.image +
         static_cast<std::size_t>(row) * s.row;
}

// GL 1.5 table 2.9: unsigned c / (2^n - 1), signed (2c + 1) / (2^n - 1).
template <typename T>
float normalized(T c) {
  if constexpr (std::is_same_v<T, float>) {
    return c;
  } else {
    constexpr double max = static_cast<double>(std::numeric_limits<std::make_unsigned_t<T>>::max());
    if constexpr (std::is_signed_v<T>) {
      return static_cast<float>((2.0 * static_cast<double>(c) + 1.0) / max);
    } else {
      return static_cast<float>(static_cast<double>(c) / max);
    }
  }
}

// n components of a row of `count` elements of T, normalized.
template <typename T>
void loadNormalized(const uint8_t* src, std::size_t count, bool swap, float* out) {
  for (std::size_t i = 0; i < count; ++i)
    out[i] = normalized(loadElement<T>(src + i * sizeof(T), swap));
}

void loadComponents(PixelType t, const uint8_t* src, std::size_t count, bool swap, float* out) {
  switch (t) {
    case PixelType::UByte:
      return loadNormalized<uint8_t>(src, count, swap, out);
    case PixelType::Byte:
      return loadNormalized<int8_t>(src, count, swap, out);
    case PixelType::UShort:
      return loadNormalized<uint16_t>(src, count, swap, out);
    case PixelType::Short:
      return loadNormalized<int16_t>(src, count, swap, out);
    case PixelType::UInt:
      return loadNormalized<uint32_t>(src, count, swap, out);
    case PixelType::Int:
      return loadNormalized<int32_t>(src, count, swap, out);
    default:
      return loadNormalized<float>(src, count, swap, out);
  }
}

// A row of packed elements, each to L.count normalized components in the
// element's component order.
void loadPacked(PixelType t, const uint8_t* src, std::size_t pixels, bool swap, float* out) {
  const PackedLayout L = packedLayout(t);
  const auto n = static_cast<std::size_t>(L.count);
  for (std::size_t i = 0; i < pixels; ++i) {
    const uint8_t* p = src + i * static_cast<std::size_t>(L.bytes);
    uint32_t word = 0;
    if (L.bytes == 1) {
      word = *p;
    } else if (L.bytes == 2) {
      word = loadElement<uint16_t>(p, swap);
    } else {
      word = loadElement<uint32_t>(p, swap);
    }
    int high = 8 * L.bytes, low = 0;
    for (std::size_t c = 0; c < n; ++c) {
      const int bits = L.bits[c];
      int shift = 0;
      if (L.reversed) {
        shift = low;
        low += bits;
      } else {
        high -= bits;
        shift = high;
      }
      const uint32_t max = (1u << bits) - 1u;
      out[i * n + c] =
          static_cast<float>(static_cast<double>((word >> shift) & max) / static_cast<double>(max));
    }
  }
}

// Which RGBA channel each element of a group of format f feeds (-1: the
// luminance element, copied to R, G and B).
std::array<int, 4> channelsOf(PixelFormat f) {
  switch (f) {
    case PixelFormat::Green:
      return {1, 0, 0, 0};
    case PixelFormat::Blue:
      return {2, 0, 0, 0};
    case PixelFormat::Alpha:
      return {3, 0, 0, 0};
    case PixelFormat::BGR:
    case PixelFormat::BGRA:
      return {2, 1, 0, 3};
    case PixelFormat::Luminance:
    case PixelFormat::LuminanceAlpha:
      return {-1, 3, 0, 0};
    default:  // Red, RGB, RGBA (depth/stencil are not colour formats: as Red)
      return {0, 1, 2, 3};
  }
}

}  // namespace

std::size_t unpackExtent(PixelFormat f, PixelType t, const UnpackLayout& layout, int w, int h,
                         int d) {
  if (w <= 0 || h <= 0 || d <= 0) return 0;
  const Strides s = strides(f, t, layout, w, h);
  const std::size_t lastRow =
      mulAdd(size(d - 1), s.image, mulAdd(size(h - 1), s.row, mulAdd(size(w), s.pixel, 0)));
  return mulAdd(1, s.first, lastRow);
}

std::size_t bitmapExtent(const UnpackLayout& layout, int w, int h) {
  if (w <= 0 || h <= 0) return 0;
  const std::size_t stride = bitmapStride(layout, w);
  const std::size_t skip = size(layout.skipPixels);
  const std::size_t first = mulAdd(size(layout.skipRows), stride, skip / 8);
  const std::size_t lastRowBytes = (skip % 8 + size(w) + 7) / 8;
  return mulAdd(size(h - 1), stride, mulAdd(1, first, lastRowBytes));
}

void unpackColor(PixelFormat f, PixelType t, const UnpackLayout& layout, int w, int h, int d,
                 const void* data, float* out) {
  if (w <= 0 || h <= 0 || d <= 0) return;
  const Strides s = strides(f, t, layout, w, h);
  const bool packed = isPackedType(t);
  const auto n = static_cast<std::size_t>(packed ? packedComponents(t) : componentCount(f));
  const std::array<int, 4> channel = channelsOf(f);
  const std::size_t width = size(w);
  std::vector<float> elements(width * n);
  for (int image = 0; image < d; ++image) {
    for (int row = 0; row < h; ++row) {
      const uint8_t* src = rowAt(data, s, image, row);
      if (packed) {
        loadPacked(t, src, width, layout.swapBytes, elements.data());
      } else {
        loadComponents(t, src, width * n, layout.swapBytes, elements.data());
      }
      for (std::size_t i = 0; i < width; ++i, out += 4) {
        out[0] = out[1] = out[2] = 0.0f;
        out[3] = 1.0f;
        for (std::size_t c = 0; c < n; ++c) {
          const float v = elements[i * n + c];
          const int ch = channel[c];
          if (ch < 0) {
            out[0] = out[1] = out[2] = v;
          } else {
            out[ch] = v;
          }
        }
      }
    }
  }
}

void unpackDepth(PixelType t, const UnpackLayout& layout, int w, int h, const void* data,
                 float* out) {
  if (w <= 0 || h <= 0) return;
  const Strides s = strides(PixelFormat::Depth, t, layout, w, h);
  for (int row = 0; row < h; ++row, out += w)
    loadComponents(t, rowAt(data, s, 0, row), size(w), layout.swapBytes, out);
}

namespace {

template <typename T>
void loadIndices(const uint8_t* src, std::size_t count, bool swap, uint32_t* out) {
  for (std::size_t i = 0; i < count; ++i) {
    const T v = loadElement<T>(src + i * sizeof(T), swap);
    if constexpr (std::is_same_v<T, float>) {
      // Truncation toward zero; out-of-range and NaN values become 0.
      out[i] = std::isfinite(v) && std::fabs(v) < 2147483648.0f
                   ? static_cast<uint32_t>(static_cast<int64_t>(v))
                   : 0u;
    } else {
      out[i] = static_cast<uint32_t>(static_cast<int64_t>(v));  // sign-extends
    }
  }
}

}  // namespace

void unpackIndex(PixelType t, const UnpackLayout& layout, int w, int h, const void* data,
                 uint32_t* out) {
  if (w <= 0 || h <= 0) return;
  const Strides s = strides(PixelFormat::Stencil, t, layout, w, h);
  const std::size_t width = size(w);
  for (int row = 0; row < h; ++row, out += w) {
    const uint8_t* src = rowAt(data, s, 0, row);
    switch (t) {
      case PixelType::UByte:
        loadIndices<uint8_t>(src, width, layout.swapBytes, out);
        break;
      case PixelType::Byte:
        loadIndices<int8_t>(src, width, layout.swapBytes, out);
        break;
      case PixelType::UShort:
        loadIndices<uint16_t>(src, width, layout.swapBytes, out);
        break;
      case PixelType::Short:
        loadIndices<int16_t>(src, width, layout.swapBytes, out);
        break;
      case PixelType::UInt:
        loadIndices<uint32_t>(src, width, layout.swapBytes, out);
        break;
      case PixelType::Int:
        loadIndices<int32_t>(src, width, layout.swapBytes, out);
        break;
      default:
        loadIndices<float>(src, width, layout.swapBytes, out);
        break;
    }
  }
}

void unpackBitmap(const UnpackLayout& layout, int w, int h, const void* data, uint8_t* out) {
  if (w <= 0 || h <= 0) return;
  const std::size_t stride = bitmapStride(layout, w);
  const auto* base = static_cast<const uint8_t*>(data) + size(layout.skipRows) * stride;
  for (int row = 0; row < h; ++row) {
    const uint8_t* src = base + static_cast<std::size_t>(row) * stride;
    for (std::size_t i = 0; i < size(w); ++i) {
      const std::size_t bit = size(layout.skipPixels) + i;
      const unsigned shift = layout.lsbFirst ? bit % 8 : 7 - bit % 8;
      *out++ = static_cast<uint8_t>((src[bit / 8] >> shift) & 1u);
    }
  }
}

UnpackRun unpackRun(PixelFormat f, PixelType t, const UnpackLayout& layout, int w, int h, int row,
                    int64_t first, const void* data) {
  const Strides s = strides(f, t, layout, w, h);
  UnpackRun r;
  r.layout.alignment = layout.alignment;
  r.layout.swapBytes = layout.swapBytes;
  r.data = static_cast<const uint8_t*>(data) + s.first + size(row) * s.row +
           static_cast<std::size_t>(std::max<int64_t>(first, 0)) * s.pixel;
  return r;
}

UnpackRun bitmapRun(const UnpackLayout& layout, int w, int row, int64_t first, const void* data) {
  const std::size_t stride = bitmapStride(layout, w);
  const std::size_t bit =
      size(layout.skipPixels) + static_cast<std::size_t>(std::max<int64_t>(first, 0));
  UnpackRun r;
  r.layout.alignment = 1;
  r.layout.lsbFirst = layout.lsbFirst;
  r.layout.skipPixels = static_cast<int>(bit % 8);
  r.data =
      static_cast<const uint8_t*>(data) + (size(layout.skipRows) + size(row)) * stride + bit / 8;
  return r;
}

void unpackIndexRun(std::optional<PixelType> t, const UnpackLayout& layout, int w, int h, int image,
                    int row, int64_t first, int count, const void* data, std::vector<uint8_t>& bits,
                    uint32_t* out) {
  if (count <= 0) return;
  const auto n = static_cast<std::size_t>(count);
  const std::size_t at = static_cast<std::size_t>(std::max<int64_t>(first, 0));
  if (t) {
    const Strides s = strides(PixelFormat::Stencil, *t, layout, w, h);
    UnpackLayout run;
    run.alignment = layout.alignment;
    run.swapBytes = layout.swapBytes;
    unpackIndex(*t, run, count, 1, rowAt(data, s, image, row) + at * s.pixel, out);
    return;
  }
  // Bitmap images lie imageHeight rows apart, as typed ones do (§3.8.1).
  const std::size_t rows = layout.imageHeight > 0 ? size(layout.imageHeight) : size(h);
  const std::size_t rowIndex = (size(layout.skipImages) + size(image)) * rows + size(row);
  const UnpackRun r = bitmapRun(layout, w, 0, first, data);
  bits.resize(n);
  unpackBitmap(r.layout, count, 1,
               static_cast<const uint8_t*>(r.data) + rowIndex * bitmapStride(layout, w),
               bits.data());
  std::copy(bits.begin(), bits.end(), out);
}

}  // namespace softgl::raster
