#include "state/read_pixels.hpp"

#include <optional>
#include <vector>

#include <GL/glext.h>

#include "raster/pixel_pack.hpp"
#include "state/gl_checks.hpp"
#include "state/pixel_formats.hpp"

namespace softgl::state {

namespace {

using raster::PixelFormat;
using raster::PixelType;

// GL_STENCIL_INDEX with GL_BITMAP: bit 0 of each stencil value, packed as a
// bitmap.
void readStencilBitmap(const Context& ctx, const raster::PixelRect& r, void* pixels) {
  const raster::Framebuffer& fb = *readFramebufferOf(ctx);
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

}  // namespace

void readPixels(Context& ctx, GLint x, GLint y, GLsizei width, GLsizei height, GLenum format,
                GLenum type, void* pixels) {
  if (rejectInsideBeginEnd(ctx)) return;
  if (width < 0 || height < 0) return ctx.setError(GL_INVALID_VALUE);
  const std::optional<PixelFormat> f = pixelFormatOf(format);
  const std::optional<PixelType> t = pixelTypeOf(type);
  const bool bitmap = type == GL_BITMAP;
  if ((!f && format != GL_COLOR_INDEX) || (!t && !bitmap)) return ctx.setError(GL_INVALID_ENUM);
  // Colour index data needs a colour index visual; ours are RGBA.
  if (format == GL_COLOR_INDEX) return ctx.setError(GL_INVALID_OPERATION);
  if (bitmap && *f != PixelFormat::Stencil) return ctx.setError(GL_INVALID_ENUM);
  if (t && raster::isPackedType(*t) && !packedFormatMatches(*f, *t))
    return ctx.setError(GL_INVALID_OPERATION);
  const raster::Framebuffer* fb = readFramebufferOf(ctx);
  const int depthBits = fb ? fb->depth.bits : ctx.config.depthBits;
  const int stencilBits = fb ? fb->stencil.bits : ctx.config.stencilBits;
  if (*f == PixelFormat::Depth && depthBits == 0) return ctx.setError(GL_INVALID_OPERATION);
  if (*f == PixelFormat::Stencil && stencilBits == 0) return ctx.setError(GL_INVALID_OPERATION);
  if (!fb || !pixels || width == 0 || height == 0) return;

  const raster::PixelRect rect{x, y, width, height};
  if (bitmap) return readStencilBitmap(ctx, rect, pixels);
  const bool clamp = !isColorFormat(*f) || fb->color.clampFloat;
  raster::readPixels(*fb, rect, *f, *t, packLayout(ctx.pixelStore.pack), clamp, pixels,
                     &ctx.pixel.transfer);
}

}  // namespace softgl::state
