#include "state/pixels/read.hpp"

#include <algorithm>
#include <array>
#include <optional>

#include <GL/glext.h>

#include "raster/pixel_pack.hpp"
#include "raster/pixel_transfer.hpp"
#include "state/core/gl_checks.hpp"
#include "state/pixels/formats.hpp"

namespace softgl::state {

namespace {

using raster::PixelFormat;
using raster::PixelType;

// GL_STENCIL_INDEX with GL_BITMAP (GL 1.5 §4.3.2): each stencil index goes
// through the index shift and offset and GL_PIXEL_MAP_S_TO_S, then its bit 0
// is packed. Rows go in chunks, so memory does not follow the width.
void readStencilBitmap(const Context& ctx, const raster::PixelRect& r, void* pixels) {
  const raster::Framebuffer& fb = *readFramebufferOf(ctx);
  constexpr int kChunk = raster::kPackChunk;
  std::array<uint32_t, kChunk> index{};
  std::array<uint8_t, kChunk / 8> bits{};
  const raster::PackLayout layout = packLayout(ctx.pixelStore.pack);
  raster::PackLayout at = layout;
  at.rowLength = layout.rowLength > 0 ? layout.rowLength : r.width;  // the rectangle's stride
  for (int j = 0; j < r.height; ++j) {
    const int64_t y = int64_t{r.y} + j;
    at.skipRows = layout.skipRows + j;
    for (int i0 = 0; i0 < r.width; i0 += kChunk) {
      const int n = std::min(kChunk, r.width - i0);
      for (int i = 0; i < n; ++i) {
        const int64_t x = int64_t{r.x} + i0 + i;
        const bool inside = x >= 0 && y >= 0 && x < fb.width() && y < fb.height();
        const std::size_t f =
            inside ? static_cast<std::size_t>(y) * static_cast<std::size_t>(fb.width()) +
                         static_cast<std::size_t>(x)
                   : 0;
        // GL leaves pixels outside the window undefined; they read as 0.
        index[static_cast<std::size_t>(i)] =
            inside && f < fb.stencil.values.size() ? fb.stencil.values[f] : 0u;
      }
      raster::transferIndex(ctx.pixel.transfer, true, index.data(), static_cast<std::size_t>(n));
      bits.fill(0);
      for (int i = 0; i < n; ++i)
        if (index[static_cast<std::size_t>(i)] & 1u)
          bits[static_cast<std::size_t>(i) / 8] |= static_cast<uint8_t>(0x80u >> (i & 7));
      at.skipPixels = layout.skipPixels + i0;
      raster::packBitmap(bits.data(), n, 1, bits.size(), at, static_cast<uint8_t*>(pixels));
    }
  }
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
