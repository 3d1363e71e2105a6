#pragma once
// The per-type image kernels of gluBuild2DMipmaps: libGLU halves and
// rescales a 2D image in its own type (not in the 16-bit working form of
// gluScaleImage), each type with its own arithmetic, so the bytes it hands
// to glTexImage2D depend on the type. These kernels reproduce that
// arithmetic exactly.
#include <GL/gl.h>

#include <cstddef>
#include <cstdint>

#include "glu/image_store.hpp"

namespace softgl::glu {

// A client image as the kernels read it: rows `rowBytes` apart (alignment
// padding included), images `imageBytes` apart, `size` readable bytes from
// `data`; `swap` is the GL_UNPACK_SWAP_BYTES that libGLU saw, which selects
// its code paths but (little-endian host) swaps nothing.
struct RawImage {
  const uint8_t* data = nullptr;
  std::size_t size = 0;
  GLint width = 0, height = 0, depth = 1;
  std::size_t rowBytes = 0;
  std::size_t imageBytes = 0;
  bool swap = false;
};

// The element layout of one format/type pair.
struct RawType {
  GLenum type = GL_UNSIGNED_BYTE;
  int components = 1;  // components per group (packed: per pixel)
  int elementBytes = 1;
  int groupBytes = 1;  // one pixel
  bool packed = false;
};

RawType rawTypeOf(GLenum format, GLenum type);

// Halves `in` (power-of-two sides, not 1x1) into tightly packed `out`.
void halveRaw(const RawType& t, const RawImage& in, uint8_t* out);
// Halves a 3D `in` of depth > 1 (power-of-two sides) into `out` as libGLU's
// halveImage3D and halveImagePackedPixel3D do, walking the image by its
// `rowBytes` and `imageBytes` even where libGLU's walk strays from the
// image's true layout (padded rows, the packed one-row and one-column
// slices): bytes past `size` read as 0.
void halveRaw3D(const RawType& t, const RawImage& in, uint8_t* out);
// Box-filters `in` to wout x hout into tightly packed `out` (halves when the
// sizes are exactly half).
void scaleRaw(const RawType& t, const RawImage& in, GLint wout, GLint hout, uint8_t* out);

// Shared by the 2D and 3D kernels.
namespace kernel {
// The element at byte `at` of `in` (0 past its end or before its start).
uint32_t load(const RawType& t, const RawImage& in, int64_t at);
void store(const RawType& t, uint8_t* out, uint32_t v);
float asFloatBits(uint32_t u);
// double -> 32-bit integer as x86-64's cvtt conversions give it.
int32_t toInt32(double v);
uint32_t toUint32(double v);
// A packed pixel's components normalised to float, and back (libGLU's
// extract<type> and shove<type> routines).
void extractPacked(const PackedLayout& l, uint32_t u, float c[4]);
uint32_t shovePacked(GLenum type, const PackedLayout& l, const float c[4]);
// One packed output pixel: the `n` (at most 8) pixels at byte offsets `offs`
// of `in`, averaged as normalised floats in libGLU's order.
uint32_t averagePacked(const RawType& t, const PackedLayout& l, const RawImage& in,
                       const int64_t* offs, int n);
}  // namespace kernel

}  // namespace softgl::glu
