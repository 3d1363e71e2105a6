#pragma once
// The per-type image kernels of gluBuild2DMipmaps: libGLU halves and
// rescales a 2D image in its own type (not in the 16-bit working form of
// gluScaleImage), each type with its own arithmetic, so the bytes it hands
// to glTexImage2D depend on the type. These kernels reproduce that
// arithmetic exactly.
#include <GL/gl.h>

#include <cstddef>
#include <cstdint>

namespace softgl::glu {

// A client image as the kernels read it: rows `rowBytes` apart (alignment
// padding included), `size` readable bytes from `data`; `swap` is the
// GL_UNPACK_SWAP_BYTES that libGLU saw, which selects its code paths but
// (little-endian host) swaps nothing.
struct RawImage {
  const uint8_t* data = nullptr;
  std::size_t size = 0;
  GLint width = 0, height = 0;
  std::size_t rowBytes = 0;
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
// Box-filters `in` to wout x hout into tightly packed `out` (halves when the
// sizes are exactly half).
void scaleRaw(const RawType& t, const RawImage& in, GLint wout, GLint hout, uint8_t* out);

}  // namespace softgl::glu
