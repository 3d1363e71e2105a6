#pragma once
// Filling a texture image's store: allocation, client pixels through unpack
// and pixel transfer, and float rectangles (glCopyTexImage, mipmaps).
#include "raster/pixel_pack.hpp"
#include "state/texture.hpp"
#include "state/texture_formats.hpp"

namespace softgl::state {

// Sizes the store for the image (zero-filled); false when out of memory.
bool allocateTexels(TexImage& im, const InternalFormat& fmt);

// Unpacks w x h x d client pixels into the image at store position (x0, y0, z0)
// (border included), applying the pixel transfer. False when out of memory.
bool uploadTexels(Context& ctx, TexImage& im, const InternalFormat& fmt, int x0, int y0, int z0,
                  int w, int h, int d, raster::PixelFormat pf, raster::PixelType pt,
                  const TexSource& src);

// Stores one row of n float RGBA values (or depth values for depth formats)
// at store position (x0, y, z).
void storeRow(TexImage& im, const InternalFormat& fmt, int x0, int y, int z, int n,
              const float* values);

}  // namespace softgl::state
