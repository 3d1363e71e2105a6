// libGLU's 3D halving for gluBuild3DMipmaps (halveImage3D, halveImageSlice,
// halveImagePackedPixel3D and halveImagePackedPixelSlice): unpacked types
// sum their 8 (4 on a one-row or one-column slice, 2 on a one-pixel column)
// elements in double and truncate; packed pixels average normalised floats.
// The byte walks are libGLU's own, quirks included:
// - after each image it adds the image's pad as if rows had none, so padded
//   rows shift every later image;
// - its packed one-row and one-column slices advance two images per output
//   pixel, not per output row.
#include <cstring>

#include "glu/mipmap_kernels.hpp"

namespace softgl::glu {

namespace {

using namespace kernel;

// An element as libGLU's extract<type> routines return it.
double extract(const RawType& t, const RawImage& in, int64_t at) {
  const uint32_t u = load(t, in, at);
  switch (t.type) {
    case GL_UNSIGNED_BYTE:
    case GL_UNSIGNED_SHORT:
    case GL_UNSIGNED_INT:
      return double(u);
    case GL_BYTE:
      return double(int8_t(u));
    case GL_SHORT:
      return double(int16_t(u));
    case GL_INT:
      return double(int32_t(u));
    default:  // GL_FLOAT; its swap path converts the element as an integer
      return in.swap ? double(float(u)) : double(asFloatBits(u));
  }
}

// libGLU's shove<type>: a C conversion of the average to the type.
uint32_t shove(GLenum type, double v) {
  switch (type) {
    case GL_UNSIGNED_INT:
      return toUint32(v);
    case GL_FLOAT: {
      const auto f = static_cast<float>(v);
      uint32_t u;
      std::memcpy(&u, &f, 4);
      return u;
    }
    default:  // the narrower types truncate through a 32-bit integer
      return uint32_t(toInt32(v));
  }
}

// One walk position: the byte offset of the current output element's first
// sample, and the output written so far.
struct Walk {
  int64_t src = 0;
  uint8_t* out;
};

// Unpacked: each component of one output group from `n` samples at `offs`.
void averageGroup(const RawType& t, const RawImage& in, Walk& w, const int64_t* offs, int n) {
  for (int c = 0; c < t.components; ++c) {
    double sum = 0;
    for (int k = 0; k < n; ++k) sum += extract(t, in, w.src + offs[k]);
    store(t, w.out, shove(t.type, sum / double(n)));
    w.out += t.elementBytes;
    w.src += t.elementBytes;
  }
}

void halveUnpacked(const RawType& t, const RawImage& in, uint8_t* out) {
  const GLint width = in.width, height = in.height, depth = in.depth;
  const auto g = int64_t(t.groupBytes), row = int64_t(in.rowBytes), img = int64_t(in.imageBytes);
  const int64_t rowPad = row - width * g, imagePad = img - int64_t(width) * height * g;
  Walk w{0, out};
  if (width == 1 && height == 1) {  // one pixel column through the images
    const int64_t offs[2] = {0, img};
    for (GLint z = 0; z < depth / 2; ++z) {
      averageGroup(t, in, w, offs, 2);
      w.src += row;
    }
  } else if (height == 1) {  // a row through the images
    const int64_t offs[4] = {0, g, img, img + g};
    for (GLint z = 0; z < depth / 2; ++z) {
      for (GLint x = 0; x < width / 2; ++x) {
        averageGroup(t, in, w, offs, 4);
        w.src += g;
      }
      w.src += rowPad + row;
    }
  } else if (width == 1) {  // a column through the images
    const int64_t offs[4] = {0, row, img, img + row};
    for (GLint z = 0; z < depth / 2; ++z) {
      for (GLint y = 0; y < height / 2; ++y) {
        averageGroup(t, in, w, offs, 4);
        w.src += rowPad + row;
      }
      w.src += imagePad + img;
    }
  } else {
    const int64_t offs[8] = {0, g, row, row + g, img, g + img, row + img, row + g + img};
    for (GLint z = 0; z < depth / 2; ++z) {
      for (GLint y = 0; y < height / 2; ++y) {
        for (GLint x = 0; x < width / 2; ++x) {
          averageGroup(t, in, w, offs, 8);
          w.src += g;
        }
        w.src += rowPad + row;
      }
      w.src += imagePad + img;
    }
  }
}

// Packed: one output pixel from `n` samples at `offs` from the walk.
void averagePixel(const RawType& t, const PackedLayout& l, const RawImage& in, Walk& w,
                  const int64_t* offs, int n) {
  int64_t at[8];
  for (int k = 0; k < n; ++k) at[k] = w.src + offs[k];
  store(t, w.out, averagePacked(t, l, in, at, n));
  w.out += t.groupBytes;
}

void halvePacked(const RawType& t, const RawImage& in, uint8_t* out) {
  const PackedLayout l = packedLayout(t.type);
  const GLint width = in.width, height = in.height, depth = in.depth;
  const auto px = int64_t(t.groupBytes), row = int64_t(in.rowBytes), img = int64_t(in.imageBytes);
  Walk w{0, out};
  if (width == 1 || height == 1) {
    const int64_t step = width == 1 && height == 1 ? 0 : (height == 1 ? px : row);
    const int64_t pair[2] = {0, img}, quad[4] = {0, step, img, img + step};
    const GLint n = step == 0 ? 1 : (height == 1 ? width : height) / 2;
    for (GLint z = 0; z < depth / 2; ++z)
      for (GLint i = 0; i < n; ++i) {
        averagePixel(t, l, in, w, step == 0 ? pair : quad, step == 0 ? 2 : 4);
        w.src += 2 * img;
      }
    return;
  }
  const int64_t offs[8] = {0, px, row, row + px, img, px + img, row + img, row + px + img};
  for (GLint z = 0; z < depth / 2; ++z) {
    for (GLint y = 0; y < height / 2; ++y) {
      for (GLint x = 0; x < width / 2; ++x) {
        averagePixel(t, l, in, w, offs, 8);
        w.src += 2 * px;
      }
      w.src += row - width * px + row;
    }
    w.src += img;
  }
}

}  // namespace

void halveRaw3D(const RawType& t, const RawImage& in, uint8_t* out) {
  if (t.packed) return halvePacked(t, in, out);
  halveUnpacked(t, in, out);
}

}  // namespace softgl::glu
