#pragma once
// Unpacking pixel rectangles from client memory (GL 1.5 §3.6.4): the inverse
// of pixel_pack. One path for glDrawPixels, glTexImage*/glTexSubImage*,
// glPolygonStipple-style bitmaps and buffer-object sources. The state layer
// maps GL enums onto PixelFormat/PixelType and checks the errors first.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "raster/pixel_pack.hpp"

namespace softgl::raster {

// The unpack pixel-store parameters, already validated (3D terms for
// glTexImage3D; 2D callers leave imageHeight/skipImages at 0).
struct UnpackLayout {
  int alignment = 4;    // 1, 2, 4 or 8
  int rowLength = 0;    // pixels per row in memory; 0 = the rectangle's width
  int imageHeight = 0;  // rows per image in memory; 0 = the rectangle's height
  int skipPixels = 0, skipRows = 0, skipImages = 0;
  bool swapBytes = false;
  bool lsbFirst = false;  // bitmaps only
};

// Bytes from `data` to one past the last byte the unpack of a w x h x d
// rectangle reads (0 for an empty rectangle): the bound a buffer-object or
// bounds check uses. Saturates instead of overflowing.
std::size_t unpackExtent(PixelFormat f, PixelType t, const UnpackLayout& layout, int w, int h,
                         int d);
// The same bound for a GL_BITMAP rectangle (unpackBitmap).
std::size_t bitmapExtent(const UnpackLayout& layout, int w, int h);

// Converts w x h x d pixels of a colour format to float RGBA, out[4 * i],
// i = (image * h + row) * w + column, row 0 = the first (bottom) row in memory.
// Components are converted per GL 1.5 table 2.9 (unsigned: c / (2^n - 1),
// signed: (2c + 1) / (2^n - 1), float as is), not clamped (pixel transfer
// comes next). LUMINANCE is copied to R, G and B (§3.6.4 "Conversion to
// RGB"; a luminance texture takes R) and LUMINANCE_ALPHA's second element
// goes to A; other missing R, G, B are 0 and a missing A is 1. Packed types
// hold the format's components in its order (BGRA: B first).
void unpackColor(PixelFormat f, PixelType t, const UnpackLayout& layout, int w, int h, int d,
                 const void* data, float* out);

// DEPTH_COMPONENT to floats, converted as colour components and not clamped
// (§3.6.5 clamps to [0,1] after depth scale and bias); STENCIL_INDEX (or any
// index) to integers: signed types sign-extended, floats truncated toward
// zero (GL leaves the fraction to INDEX_SHIFT; we keep none). Packed types
// are not index/depth types (the caller rejects them).
void unpackDepth(PixelType t, const UnpackLayout& layout, int w, int h, const void* data,
                 float* out);
void unpackIndex(PixelType t, const UnpackLayout& layout, int w, int h, const void* data,
                 uint32_t* out);

// A GL_BITMAP rectangle (glBitmap, glPolygonStipple): out[i] = 0 or 1.
void unpackBitmap(const UnpackLayout& layout, int w, int h, const void* data, uint8_t* out);

// A run of groups first .. of row `row` (of image 0) of the w-wide rectangle
// that `layout` and `data` describe, as the data and layout of a run x 1
// rectangle: unpacks a huge rectangle a piece at a time, without int
// overflow in the skips.
struct UnpackRun {
  const void* data = nullptr;
  UnpackLayout layout;
};
UnpackRun unpackRun(PixelFormat f, PixelType t, const UnpackLayout& layout, int w, int h, int row,
                    int64_t first, const void* data);
UnpackRun bitmapRun(const UnpackLayout& layout, int w, int row, int64_t first, const void* data);

// `count` index groups (GL_COLOR_INDEX, GL_STENCIL_INDEX) of row `row` of image
// `image` of the w x h (x d) rectangle, from group `first`: elements of type t,
// or, when t is empty, GL_BITMAP bits as the indices 0 and 1 (`bits` is scratch
// for them). The one index unpack of glDrawPixels and the texture images.
void unpackIndexRun(std::optional<PixelType> t, const UnpackLayout& layout, int w, int h, int image,
                    int row, int64_t first, int count, const void* data, std::vector<uint8_t>& bits,
                    uint32_t* out);

}  // namespace softgl::raster
