#include "state/read_pixels.hpp"

#include <optional>
#include <vector>

#include <GL/glext.h>

#include "raster/pixel_pack.hpp"
#include "state/gl_checks.hpp"

namespace softgl::state {

namespace {

using raster::PixelFormat;
using raster::PixelType;

std::optional<PixelFormat> formatOf(GLenum format) {
  switch (format) {
    case GL_RED:
      return PixelFormat::Red;
    case GL_GREEN:
      return PixelFormat::Green;
    case GL_BLUE:
      return PixelFormat::Blue;
    case GL_ALPHA:
      return PixelFormat::Alpha;
    case GL_RGB:
      return PixelFormat::RGB;
    case GL_RGBA:
      return PixelFormat::RGBA;
    case GL_BGR:
      return PixelFormat::BGR;
    case GL_BGRA:
      return PixelFormat::BGRA;
    case GL_LUMINANCE:
      return PixelFormat::Luminance;
    case GL_LUMINANCE_ALPHA:
      return PixelFormat::LuminanceAlpha;
    case GL_DEPTH_COMPONENT:
      return PixelFormat::Depth;
    case GL_STENCIL_INDEX:
      return PixelFormat::Stencil;
    default:
      return std::nullopt;
  }
}

// GL_BITMAP is handled by the caller.
std::optional<PixelType> typeOf(GLenum type) {
  switch (type) {
    case GL_UNSIGNED_BYTE:
      return PixelType::UByte;
    case GL_BYTE:
      return PixelType::Byte;
    case GL_UNSIGNED_SHORT:
      return PixelType::UShort;
    case GL_SHORT:
      return PixelType::Short;
    case GL_UNSIGNED_INT:
      return PixelType::UInt;
    case GL_INT:
      return PixelType::Int;
    case GL_FLOAT:
      return PixelType::Float;
    case GL_UNSIGNED_BYTE_3_3_2:
      return PixelType::UByte332;
    case GL_UNSIGNED_BYTE_2_3_3_REV:
      return PixelType::UByte233Rev;
    case GL_UNSIGNED_SHORT_5_6_5:
      return PixelType::UShort565;
    case GL_UNSIGNED_SHORT_5_6_5_REV:
      return PixelType::UShort565Rev;
    case GL_UNSIGNED_SHORT_4_4_4_4:
      return PixelType::UShort4444;
    case GL_UNSIGNED_SHORT_4_4_4_4_REV:
      return PixelType::UShort4444Rev;
    case GL_UNSIGNED_SHORT_5_5_5_1:
      return PixelType::UShort5551;
    case GL_UNSIGNED_SHORT_1_5_5_5_REV:
      return PixelType::UShort1555Rev;
    case GL_UNSIGNED_INT_8_8_8_8:
      return PixelType::UInt8888;
    case GL_UNSIGNED_INT_8_8_8_8_REV:
      return PixelType::UInt8888Rev;
    case GL_UNSIGNED_INT_10_10_10_2:
      return PixelType::UInt1010102;
    case GL_UNSIGNED_INT_2_10_10_10_REV:
      return PixelType::UInt2101010Rev;
    default:
      return std::nullopt;
  }
}

raster::PackLayout packLayout(const PixelStore& p) {
  return {p.alignment, p.rowLength, p.skipPixels, p.skipRows, p.swapBytes, p.lsbFirst};
}

// GL_STENCIL_INDEX with GL_BITMAP: bit 0 of each stencil value, packed as a
// bitmap.
void readStencilBitmap(const Context& ctx, const raster::PixelRect& r, void* pixels) {
  const raster::Framebuffer& fb = *ctx.framebuffer;
  const std::size_t rowBytes = (static_cast<std::size_t>(r.width) + 7) / 8;
  std::vector<uint8_t> bits(rowBytes * static_cast<std::size_t>(r.height), 0);
  for (int j = 0; j < r.height; ++j) {
    for (int i = 0; i < r.width; ++i) {
      const int x = r.x + i, y = r.y + j;
      if (x < 0 || y < 0 || x >= fb.width() || y >= fb.height()) continue;
      const std::size_t at = static_cast<std::size_t>(y) * static_cast<std::size_t>(fb.width()) +
                             static_cast<std::size_t>(x);
      if (at < fb.stencil.values.size() && (fb.stencil.values[at] & 1u))
        bits[static_cast<std::size_t>(j) * rowBytes + static_cast<std::size_t>(i) / 8] |=
            static_cast<uint8_t>(0x80u >> (i & 7));
    }
  }
  raster::packBitmap(bits.data(), r.width, r.height, rowBytes, packLayout(ctx.pixelStore.pack),
                     static_cast<uint8_t*>(pixels));
}

bool isColor(PixelFormat f) {
  return f != PixelFormat::Depth && f != PixelFormat::Stencil;
}

// GL 1.2: the 3-component packed types go with GL_RGB, the others with
// GL_RGBA or GL_BGRA.
bool packedFormatMatches(PixelFormat f, PixelType t) {
  if (raster::packedComponents(t) == 3) return f == PixelFormat::RGB;
  return f == PixelFormat::RGBA || f == PixelFormat::BGRA;
}

}  // namespace

void readPixels(Context& ctx, GLint x, GLint y, GLsizei width, GLsizei height, GLenum format,
                GLenum type, void* pixels) {
  if (rejectInsideBeginEnd(ctx)) return;
  if (width < 0 || height < 0) return ctx.setError(GL_INVALID_VALUE);
  const std::optional<PixelFormat> f = formatOf(format);
  const std::optional<PixelType> t = typeOf(type);
  const bool bitmap = type == GL_BITMAP;
  if ((!f && format != GL_COLOR_INDEX) || (!t && !bitmap)) return ctx.setError(GL_INVALID_ENUM);
  // Colour index data needs a colour index visual; ours are RGBA.
  if (format == GL_COLOR_INDEX) return ctx.setError(GL_INVALID_OPERATION);
  if (bitmap && *f != PixelFormat::Stencil) return ctx.setError(GL_INVALID_ENUM);
  if (t && raster::isPackedType(*t) && !packedFormatMatches(*f, *t))
    return ctx.setError(GL_INVALID_OPERATION);
  const raster::Framebuffer* fb = ctx.framebuffer;
  const int depthBits = fb ? fb->depth.bits : ctx.config.depthBits;
  const int stencilBits = fb ? fb->stencil.bits : ctx.config.stencilBits;
  if (*f == PixelFormat::Depth && depthBits == 0) return ctx.setError(GL_INVALID_OPERATION);
  if (*f == PixelFormat::Stencil && stencilBits == 0) return ctx.setError(GL_INVALID_OPERATION);
  if (!fb || !pixels || width == 0 || height == 0) return;

  const raster::PixelRect rect{x, y, width, height};
  if (bitmap) return readStencilBitmap(ctx, rect, pixels);
  const bool clamp = !isColor(*f) || fb->color.clampFloat;
  raster::readPixels(*fb, rect, *f, *t, packLayout(ctx.pixelStore.pack), clamp, pixels);
}

}  // namespace softgl::state
