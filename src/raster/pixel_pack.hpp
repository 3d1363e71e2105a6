#pragma once
// Packing pixel rectangles into client memory (GL 1.5 §4.3.2, glReadPixels;
// §3.6 for the memory layout). The raster layer's own names for formats and
// types; the state layer maps GL enums onto them and checks the errors.
#include <cstddef>
#include <cstdint>

#include "raster/framebuffer.hpp"
#include "raster/pixel_transfer.hpp"

namespace softgl::raster {

// Pixels packed per step of a row: the fixed scratch size of the pack paths.
inline constexpr int kPackChunk = 1024;

enum class PixelFormat : uint8_t {
  Red,
  Green,
  Blue,
  Alpha,
  RGB,
  RGBA,
  BGR,
  BGRA,
  Luminance,
  LuminanceAlpha,
  Depth,
  Stencil,
};

enum class PixelType : uint8_t {
  UByte,
  Byte,
  UShort,
  Short,
  UInt,
  Int,
  Float,
  // GL 1.2 packed types: one element per pixel, first component in the most
  // significant bits (Rev: in the least significant bits).
  UByte332,
  UByte233Rev,
  UShort565,
  UShort565Rev,
  UShort4444,
  UShort4444Rev,
  UShort5551,
  UShort1555Rev,
  UInt8888,
  UInt8888Rev,
  UInt1010102,
  UInt2101010Rev,
};

// The pack pixel-store parameters, already validated (imageHeight and
// skipImages only for 3D images, glGetTexImage).
struct PackLayout {
  int alignment = 4;  // 1, 2, 4 or 8
  int rowLength = 0;  // pixels per row in memory; 0 = the rectangle's width
  int skipPixels = 0, skipRows = 0;
  bool swapBytes = false;
  bool lsbFirst = false;  // bitmaps only
  int imageHeight = 0;    // rows per image in memory; 0 = the rectangle's height
  int skipImages = 0;
};

int componentCount(PixelFormat f);
bool isPackedType(PixelType t);
// The number of components a packed type holds (3 or 4); 0 for other types.
int packedComponents(PixelType t);
std::size_t pixelBytes(PixelFormat f, PixelType t);
// Bytes from one row of the rectangle to the next in client memory.
std::size_t rowStride(PixelFormat f, PixelType t, const PackLayout& layout, int width);

struct PixelRect {
  int x = 0, y = 0, width = 0, height = 0;  // window coordinates, y = 0 the bottom row
};

// glReadPixels: packs the rectangle of the framebuffer into dest, bottom row
// first. Colour components are clamped to [0,1] when clampColor (always for
// fixed-point buffers); pixels outside the framebuffer read as 0. Only the
// bytes of the rectangle's pixels are written, never row padding. Depth and
// stencil formats need the buffer (the caller checks). With `transfer`, the
// pixel transfer operations apply before the final clamp (§4.3.2): colour
// scale, bias and maps; depth scale and bias; stencil shift, offset and map.
void readPixels(const Framebuffer& fb, const PixelRect& rect, PixelFormat format, PixelType type,
                const PackLayout& layout, bool clampColor, void* dest,
                const PixelTransfer* transfer = nullptr);

// The inverse of unpackColor: packs w x h x d RGBA pixels (rgba[4 * i],
// i = (image * h + row) * w + column) as colour format f, type t. Fixed-point
// types clamp to [0,1] (§4.3.2, so signed types never see negative values);
// the float type clamps only when `clamp`. LUMINANCE is
// R + G + B (§4.3.2), clamped as the components are. Only the rectangle's
// bytes are written, never row padding.
void packColor(PixelFormat f, PixelType t, const PackLayout& layout, int w, int h, int d,
               const double* rgba, bool clamp, void* dest);

// Packs a width x height bitmap (rows bottom first, srcRowBytes apart, bit 7
// of byte 0 = x 0) as GL_COLOR_INDEX/GL_BITMAP data; only the rectangle's
// bits are changed.
void packBitmap(const uint8_t* bits, int width, int height, std::size_t srcRowBytes,
                const PackLayout& layout, uint8_t* dest);

}  // namespace softgl::raster
