#pragma once
// GL enums of pixel rectangles onto the raster layer's names, and the
// pixel-store state as pack/unpack layouts: shared by glReadPixels,
// glDrawPixels, glCopyPixels, glBitmap and the texture image commands.
#include <optional>

#include <GL/glext.h>

#include "raster/pixel_pack.hpp"
#include "raster/pixel_unpack.hpp"
#include "state/core/context.hpp"

namespace softgl::state {

// GL_COLOR_INDEX and GL_BITMAP have no raster name: callers handle them.
std::optional<raster::PixelFormat> pixelFormatOf(GLenum format);
std::optional<raster::PixelType> pixelTypeOf(GLenum type);

inline bool isColorFormat(raster::PixelFormat f) {
  return f != raster::PixelFormat::Depth && f != raster::PixelFormat::Stencil;
}

// GL 1.2: the 3-component packed types go with GL_RGB, the others with
// GL_RGBA or GL_BGRA.
inline bool packedFormatMatches(raster::PixelFormat f, raster::PixelType t) {
  if (raster::packedComponents(t) == 3) return f == raster::PixelFormat::RGB;
  return f == raster::PixelFormat::RGBA || f == raster::PixelFormat::BGRA;
}

inline raster::PackLayout packLayout(const PixelStore& p) {
  raster::PackLayout l;
  l.alignment = p.alignment;
  l.rowLength = p.rowLength;
  l.skipPixels = p.skipPixels;
  l.skipRows = p.skipRows;
  l.swapBytes = p.swapBytes;
  l.lsbFirst = p.lsbFirst;
  l.imageHeight = p.imageHeight;
  l.skipImages = p.skipImages;
  return l;
}

inline raster::UnpackLayout unpackLayout(const PixelStore& p) {
  raster::UnpackLayout l;
  l.alignment = p.alignment;
  l.rowLength = p.rowLength;
  l.imageHeight = p.imageHeight;
  l.skipPixels = p.skipPixels;
  l.skipRows = p.skipRows;
  l.skipImages = p.skipImages;
  l.swapBytes = p.swapBytes;
  l.lsbFirst = p.lsbFirst;
  return l;
}

}  // namespace softgl::state
