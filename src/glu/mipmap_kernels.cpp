// libGLU's typed mipmap kernels (halveImage_<type>, halve1Dimage_<type>,
// scale_internal_<type> and their packed-pixel forms), with its arithmetic:
// integer averages with +2 rounding for 8/16-bit types, truncating pairs on
// one-pixel rows and columns, float or double sums for 32-bit types, float
// box-filter weights accumulated in libGLU's order, and packed pixels
// averaged as normalised floats.
#include "glu/mipmap_kernels.hpp"

#include <cmath>
#include <cstring>

#include "glu/image_store.hpp"

namespace softgl::glu {

namespace kernel {

// float/double -> 32-bit integer as x86-64's cvtt conversions give it
// (out-of-range values become 0x80000000), which is what libGLU's C
// conversions compile to.
int32_t toInt32(double v) {
  if (!(v > -2147483649.0 && v < 2147483648.0)) return INT32_MIN;
  return static_cast<int32_t>(v);
}
uint32_t toUint32(double v) {
  if (!(v > -1.0 && v < 4294967296.0)) return v < 0 ? uint32_t(toInt32(v)) : 0;
  return static_cast<uint32_t>(v);
}

// libGLU's byte "swap" macros assemble elements little-endian, which on
// x86-64 is the native order: its typed kernels never swap (only the
// GL upload of the user's level does), and the flag only picks code paths.
uint32_t load(const RawType& t, const RawImage& img, int64_t at) {
  // libGLU reads past with weight 0
  if (at < 0 || std::size_t(at) + std::size_t(t.elementBytes) > img.size) return 0;
  return loadUnsigned(img.data + at, t.elementBytes, false);
}

float asFloatBits(uint32_t u) {
  float f;
  std::memcpy(&f, &u, 4);
  return f;
}

void store(const RawType& t, uint8_t* out, uint32_t v) {
  storeUnsigned(out, t.elementBytes, false, v);
}

// Packed pixels: components normalised to float, averaged, rounded back.
void extractPacked(const PackedLayout& l, uint32_t u, float c[4]) {
  for (int k = 0; k < l.count; ++k) {
    const auto [shift, bits] = l.field[std::size_t(k)];
    const uint32_t max = (1u << bits) - 1;
    c[k] = static_cast<float>(double((u >> shift) & max) / double(max));
  }
}

uint32_t shovePacked(GLenum type, const PackedLayout& l, const float c[4]) {
  uint32_t u = 0;
  for (int k = 0; k < l.count; ++k) {
    const auto [shift, bits] = l.field[std::size_t(k)];
    const uint32_t max = (1u << bits) - 1;
    const uint32_t v = shoveComponent(type, c[k], max);
    u |= (v << shift) & (max << shift);
  }
  return u;
}

uint32_t averagePacked(const RawType& t, const PackedLayout& l, const RawImage& in,
                       const int64_t* offs, int n) {
  float c[8][4] = {}, avg[4];
  for (int i = 0; i < n; ++i) extractPacked(l, load(t, in, offs[i]), c[i]);
  for (int k = 0; k < l.count; ++k) {
    avg[k] = 0;
    for (int i = 0; i < n; ++i) avg[k] += c[i][k];
    avg[k] /= float(n);
  }
  return shovePacked(t.type, l, avg);
}

}  // namespace kernel

namespace {

using namespace kernel;

// The element value as the box filter weighs it.
float weightValue(GLenum type, uint32_t u) {
  switch (type) {
    case GL_UNSIGNED_BYTE:
    case GL_UNSIGNED_SHORT:
    case GL_UNSIGNED_INT:
      return static_cast<float>(u);
    case GL_BYTE:
      return static_cast<float>(static_cast<int8_t>(u));
    case GL_SHORT:
      return static_cast<float>(static_cast<int16_t>(u));
    case GL_INT:
      return static_cast<float>(static_cast<int32_t>(u));
    default:
      return asFloatBits(u);
  }
}

// One output element from four (2x2) or two (one row or column) inputs.
uint32_t average4(GLenum type, uint32_t a, uint32_t b, uint32_t c, uint32_t d) {
  switch (type) {
    case GL_UNSIGNED_BYTE:
    case GL_UNSIGNED_SHORT:
      return (a + b + c + d + 2) / 4;
    case GL_BYTE:
      return uint32_t((int8_t(a) + int8_t(b) + int8_t(c) + int8_t(d) + 2) / 4);
    case GL_SHORT:
      return uint32_t((int16_t(a) + int16_t(b) + int16_t(c) + int16_t(d) + 2) / 4);
    case GL_UNSIGNED_INT:
      return toUint32((double(a) + double(b) + double(c) + double(d)) / 4 + 0.5);
    case GL_INT: {
      const float s = float(int32_t(a)) + float(int32_t(b)) + float(int32_t(c)) + float(int32_t(d));
      return uint32_t(toInt32(double(s / 4) + 0.5));
    }
    default: {
      const float s = (asFloatBits(a) + asFloatBits(b) + asFloatBits(c) + asFloatBits(d)) / 4;
      uint32_t u;
      std::memcpy(&u, &s, 4);
      return u;
    }
  }
}

uint32_t average2(GLenum type, bool swap, uint32_t a, uint32_t b) {
  switch (type) {
    case GL_UNSIGNED_BYTE:
    case GL_UNSIGNED_SHORT:
      return (a + b) / 2;
    case GL_BYTE:
      return uint32_t((int8_t(a) + int8_t(b)) / 2);
    case GL_SHORT:
      return uint32_t((int16_t(a) + int16_t(b)) / 2);
    case GL_UNSIGNED_INT:
      return toUint32((double(a) + double(b)) / 2.0);
    case GL_INT:  // libGLU reads these pairs as unsigned
      return uint32_t(toInt32(double(float(a) + float(b)) / 2.0));
    default: {
      // On its swap path libGLU converts the element as an integer to float.
      const float fa = swap ? float(a) : asFloatBits(a), fb = swap ? float(b) : asFloatBits(b);
      const auto s = static_cast<float>(double(fa + fb) / 2.0);
      uint32_t u;
      std::memcpy(&u, &s, 4);
      return u;
    }
  }
}

void halvePacked(const RawType& t, const RawImage& in, uint8_t* out) {
  const PackedLayout l = packedLayout(t.type);
  const GLint w = in.width, h = in.height;
  const auto px = int64_t(t.groupBytes);
  const bool row = h == 1, column = w == 1;
  const GLint nw = column ? 1 : w / 2, nh = row ? 1 : h / 2;
  const int n = row || column ? 2 : 4;
  for (GLint y = 0; y < nh; ++y)
    for (GLint x = 0; x < nw; ++x) {
      const auto at = int64_t(row ? 0 : 2 * y) * int64_t(in.rowBytes) + int64_t(2 * x) * px;
      const int64_t step = column ? int64_t(in.rowBytes) : px;
      const int64_t offs[4] = {at, at + step, at + int64_t(in.rowBytes),
                               at + int64_t(in.rowBytes) + px};
      store(t, out, averagePacked(t, l, in, offs, n));
      out += px;
    }
}

}  // namespace

RawType rawTypeOf(GLenum format, GLenum type) {
  RawType t;
  t.type = type;
  t.packed = isPackedType(type);
  t.elementBytes = elementBytes(type);
  t.components = t.packed ? packedLayout(type).count : componentsOf(format);
  t.groupBytes = t.packed ? t.elementBytes : t.elementBytes * t.components;
  return t;
}

void halveRaw(const RawType& t, const RawImage& in, uint8_t* out) {
  if (t.packed) return halvePacked(t, in, out);
  const GLint w = in.width, h = in.height;
  const auto g = std::size_t(t.groupBytes), e = std::size_t(t.elementBytes);
  if (w == 1 || h == 1) {
    // One row or one column: pairs, truncated.
    const std::size_t step = h == 1 ? g : in.rowBytes;
    const GLint n = (h == 1 ? w : h) / 2;
    for (GLint i = 0; i < n; ++i) {
      const std::size_t at = std::size_t(i) * 2 * step;
      for (int k = 0; k < t.components; ++k, out += e) {
        const std::size_t p = at + std::size_t(k) * e;
        store(t, out, average2(t.type, in.swap, load(t, in, p), load(t, in, p + step)));
      }
    }
    return;
  }
  for (GLint y = 0; y < h / 2; ++y)
    for (GLint x = 0; x < w / 2; ++x)
      for (int k = 0; k < t.components; ++k, out += e) {
        const std::size_t p =
            std::size_t(2 * y) * in.rowBytes + std::size_t(2 * x) * g + std::size_t(k) * e;
        store(t, out,
              average4(t.type, load(t, in, p), load(t, in, p + g), load(t, in, p + in.rowBytes),
                       load(t, in, p + in.rowBytes + g)));
      }
}

namespace {

// The box of one output pixel: [lowInt + lowFrac, highInt + highFrac) per
// axis, stepped by the float ratio as libGLU steps it.
struct Axis {
  int convInt = 0;
  float convFrac = 0;
  int lowInt = 0, highInt = 0;
  float lowFrac = 0, highFrac = 0;
  void start() {
    lowInt = 0;
    lowFrac = 0;
    highInt = convInt;
    highFrac = convFrac;
  }
  void next() {
    lowInt = highInt;
    lowFrac = highFrac;
    highInt += convInt;
    highFrac += convFrac;
    if (highFrac > 1) {
      highFrac -= 1.0f;
      ++highInt;
    }
  }
};

// Accumulates one output pixel's weighted components in libGLU's order.
class BoxSum {
 public:
  BoxSum(const RawType& t, const RawImage& in) : t_(t), in_(in), layout_(packedLayout(t.type)) {}

  void pixel(std::size_t at, float weight) {
    float c[4];
    read(at, c);
    for (int k = 0; k < t_.components; ++k) totals[k] += c[k] * weight;
  }
  void pixel(std::size_t at) {
    float c[4];
    read(at, c);
    for (int k = 0; k < t_.components; ++k) totals[k] += c[k];
  }
  // The first and last column of a middle row: libGLU adds the two terms as
  // one sum, except for swapped SHORT, INT and FLOAT, which it adds apart.
  void edges(std::size_t left, float wl, std::size_t right, float wr) {
    float a[4], b[4];
    read(left, a);
    read(right, b);
    const bool apart =
        in_.swap && !t_.packed && (t_.type == GL_SHORT || t_.type == GL_INT || t_.type == GL_FLOAT);
    for (int k = 0; k < t_.components; ++k) {
      if (apart) {
        totals[k] += a[k] * wl;
        totals[k] += b[k] * wr;
      } else {
        totals[k] += a[k] * wl + b[k] * wr;
      }
    }
  }

  float totals[4] = {0, 0, 0, 0};

 private:
  void read(std::size_t at, float c[4]) const {
    if (t_.packed) return extractPacked(layout_, load(t_, in_, at), c);
    for (int k = 0; k < t_.components; ++k)
      c[k] = weightValue(t_.type, load(t_, in_, at + std::size_t(k * t_.elementBytes)));
  }
  const RawType& t_;
  const RawImage& in_;
  PackedLayout layout_;
};

void writeScaled(const RawType& t, const float totals[4], float area, uint8_t* out) {
  if (t.packed) {
    const PackedLayout l = packedLayout(t.type);
    float c[4];
    for (int k = 0; k < t.components; ++k) c[k] = totals[k] / area;
    return store(t, out, shovePacked(t.type, l, c));
  }
  for (int k = 0; k < t.components; ++k, out += t.elementBytes) {
    const float v = totals[k] / area;
    uint32_t u;
    switch (t.type) {
      case GL_UNSIGNED_INT:
        u = v >= float(UINT32_MAX) ? UINT32_MAX : toUint32(double{v});
        break;
      case GL_FLOAT:
        std::memcpy(&u, &v, 4);
        break;
      default:
        u = uint32_t(toInt32(double{v}));
        break;
    }
    store(t, out, u);
  }
}

}  // namespace

void scaleRaw(const RawType& t, const RawImage& in, GLint wout, GLint hout, uint8_t* out) {
  if (in.width == wout * 2 && in.height == hout * 2) return halveRaw(t, in, out);
  const float convy = float(in.height) / float(hout), convx = float(in.width) / float(wout);
  Axis ax, ay;
  ay.convInt = int(std::floor(double{convy}));
  ay.convFrac = convy - float(ay.convInt);
  ax.convInt = int(std::floor(double{convx}));
  ax.convFrac = convx - float(ax.convInt);
  const float area = convx * convy;
  const auto g = std::size_t(t.groupBytes), row = in.rowBytes;
  ay.start();
  for (GLint i = 0; i < hout; ++i) {
    // libGLU clamps the box's last row for unpacked types only.
    if (!t.packed && ay.highInt >= in.height) ay.highInt = in.height - 1;
    ax.start();
    for (GLint j = 0; j < wout; ++j) {
      BoxSum sum(t, in);
      const std::size_t x0 = std::size_t(ax.lowInt) * g;
      const auto rowAt = [&](int y) { return x0 + std::size_t(y) * row; };
      if (ay.highInt > ay.lowInt && ax.highInt > ax.lowInt) {
        float yw = 1 - ay.lowFrac;
        std::size_t p = rowAt(ay.lowInt);
        sum.pixel(p, yw * (1 - ax.lowFrac));
        const std::size_t left = p;
        for (int l = ax.lowInt + 1; l < ax.highInt; ++l) sum.pixel(p += g, yw);
        const std::size_t right = p += g;
        sum.pixel(p, yw * ax.highFrac);
        yw = ay.highFrac;
        p = rowAt(ay.highInt);
        sum.pixel(p, yw * (1 - ax.lowFrac));
        for (int l = ax.lowInt + 1; l < ax.highInt; ++l) sum.pixel(p += g, yw);
        sum.pixel(p += g, yw * ax.highFrac);
        for (int m = ay.lowInt + 1; m < ay.highInt; ++m)
          sum.edges(left + std::size_t(m - ay.lowInt) * row, 1 - ax.lowFrac,
                    right + std::size_t(m - ay.lowInt) * row, ax.highFrac);
      } else if (ay.highInt > ay.lowInt) {
        const float xw = ax.highFrac - ax.lowFrac;
        std::size_t p = rowAt(ay.lowInt);
        sum.pixel(p, (1 - ay.lowFrac) * xw);
        for (int m = ay.lowInt + 1; m < ay.highInt; ++m) sum.pixel(p += row, xw);
        sum.pixel(p += row, xw * ay.highFrac);
      } else if (ax.highInt > ax.lowInt) {
        const float yw = ay.highFrac - ay.lowFrac;
        std::size_t p = rowAt(ay.lowInt);
        sum.pixel(p, (1 - ax.lowFrac) * yw);
        for (int l = ax.lowInt + 1; l < ax.highInt; ++l) sum.pixel(p += g, yw);
        sum.pixel(p += g, yw * ax.highFrac);
      } else {
        sum.pixel(rowAt(ay.lowInt), (ay.highFrac - ay.lowFrac) * (ax.highFrac - ax.lowFrac));
      }
      // The whole pixels inside the box.
      for (int m = ay.lowInt + 1; m < ay.highInt; ++m)
        for (int l = ax.lowInt + 1; l < ax.highInt; ++l)
          sum.pixel(std::size_t(l) * g + std::size_t(m) * row);
      writeScaled(t, sum.totals, area,
                  out + (std::size_t(i) * std::size_t(wout) + std::size_t(j)) * g);
      ax.next();
    }
    ay.next();
  }
}

}  // namespace softgl::glu
