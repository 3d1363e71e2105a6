// glGetTexImage (GL 1.5 §6.1.4): the stored texels packed as the caller asks.
#include <new>
#include <vector>

#include <GL/glext.h>

#include "raster/pixel_pack.hpp"
#include "state/core/gl_checks.hpp"
#include "state/pixels/formats.hpp"
#include "state/texture/commands.hpp"
#include "state/texture/internal_formats.hpp"

namespace softgl::state {

bool getImageTarget(GLenum target, ImageTarget& it) {
  for (int dims = 1; dims <= 3; ++dims)
    if (imageTargetOf(target, dims, false, it)) return true;
  return false;
}

void getTexImage(Context& ctx, GLenum target, GLint level, GLenum format, GLenum type,
                 void* pixels) {
  if (rejectInsideBeginEnd(ctx)) return;
  ImageTarget it;
  if (!getImageTarget(target, it)) return ctx.setError(GL_INVALID_ENUM);
  if (level < 0 || level >= maxLevelsOf(it.target)) return ctx.setError(GL_INVALID_VALUE);
  const auto pf = pixelFormatOf(format);
  const auto pt = pixelTypeOf(type);
  if (!pf || !pt || *pf == raster::PixelFormat::Stencil) return ctx.setError(GL_INVALID_ENUM);
  if (raster::isPackedType(*pt) && !packedFormatMatches(*pf, *pt))
    return ctx.setError(GL_INVALID_OPERATION);
  const TexImage& im =
      imageObject(ctx, it).images[static_cast<size_t>(it.face)][static_cast<size_t>(level)];
  const auto fmt = internalFormatOf(im.internalFormat);
  if (!im.defined() || !fmt || pixels == nullptr) return;
  const bool depth = fmt->base == raster::TexBaseFormat::Depth;
  if ((*pf == raster::PixelFormat::Depth) != depth) return ctx.setError(GL_INVALID_OPERATION);
  const std::size_t n = static_cast<std::size_t>(im.width) * static_cast<std::size_t>(im.height) *
                        static_cast<std::size_t>(im.depth);
  std::vector<double> rgba;
  try {
    rgba.resize(4 * n);
  } catch (const std::bad_alloc&) {
    return ctx.setError(GL_OUT_OF_MEMORY);
  }
  raster::PixelFormat packAs = *pf;
  if (depth) {
    // Depth packs exactly as a red component of the same type would.
    for (std::size_t i = 0; i < n; ++i) {
      rgba[4 * i] = im.texels.depth[i];
      rgba[4 * i + 1] = rgba[4 * i + 2] = 0;
      rgba[4 * i + 3] = 1;
    }
    packAs = raster::PixelFormat::Red;
  } else {
    loadTexels(*fmt, im.texels.rgba.data(), n, rgba.data());
    // glGetTexImage's luminance is R alone, not glReadPixels' R + G + B (§6.1.4).
    if (*pf == raster::PixelFormat::Luminance || *pf == raster::PixelFormat::LuminanceAlpha)
      for (std::size_t i = 0; i < n; ++i) rgba[4 * i + 1] = rgba[4 * i + 2] = 0;
  }
  raster::packColor(packAs, *pt, packLayout(ctx.pixelStore.pack), im.width, im.height, im.depth,
                    rgba.data(), true, pixels);
}

}  // namespace softgl::state
