#pragma once
// Filling a texture image's store: allocation, client pixels through unpack
// and pixel transfer, and float rectangles (glCopyTexImage, mipmaps).
#include <optional>

#include "raster/pixel_pack.hpp"
#include "state/texture/commands.hpp"
#include "state/texture/internal_formats.hpp"

namespace softgl::state {

// The image a glTexSubImage* or glCopyTexSubImage* call writes (§3.8.2).
struct SubImageDest {
  ImageTarget target;
  TextureObject* object = nullptr;
  TexImage* image = nullptr;
  InternalFormat format{};
  int x0 = 0, y0 = 0, z0 = 0;  // store position of the region (the border is at 0)
};

// Resolves target and level (GL_INVALID_ENUM, GL_INVALID_VALUE) and requires
// a defined image (GL_INVALID_OPERATION). False, with the error set, when the
// command must stop.
bool findSubImage(Context& ctx, int dims, GLenum target, GLint level, SubImageDest& out);

// Places the w x h x d region: offsets count from the first interior texel,
// so the border is at -1; a region leaving the image is GL_INVALID_VALUE.
bool placeSubImage(Context& ctx, int dims, GLint xoffset, GLint yoffset, GLint zoffset, GLsizei w,
                   GLsizei h, GLsizei d, SubImageDest& dest);

// What a glTexImage*/glTexSubImage* call reads (checked): groups of a colour
// or depth format, or colour indices (GL_COLOR_INDEX) of `type`, GL_BITMAP bits
// when the type is empty.
struct TexPixels {
  raster::PixelFormat format = raster::PixelFormat::RGBA;
  std::optional<raster::PixelType> type;
  bool colorIndex = false;
};

// Sizes the store for the image (zero-filled); false when out of memory.
bool allocateTexels(TexImage& im, const InternalFormat& fmt);

// Unpacks w x h x d client pixels into the image at store position (x0, y0, z0)
// (border included), applying the pixel transfer; colour indices become RGBA
// as glDrawPixels makes them (§3.8.1). False when out of memory.
bool uploadTexels(Context& ctx, TexImage& im, const InternalFormat& fmt, int x0, int y0, int z0,
                  int w, int h, int d, const TexPixels& px, const TexSource& src);

// Stores one row of n float RGBA values (or depth values for depth formats)
// at store position (x0, y, z).
void storeRow(TexImage& im, const InternalFormat& fmt, int x0, int y, int z, int n,
              const float* values);

}  // namespace softgl::state
