// glCopyTexImage1D/2D and glCopyTexSubImage1D/2D/3D (GL 1.5 §3.8.2): texels
// from the read buffer, through the pixel transfer as glCopyPixels does.
#include <algorithm>
#include <new>
#include <vector>

#include <GL/glext.h>

#include "raster/pixel_pack.hpp"
#include "state/core/gl_checks.hpp"
#include "state/texture/commands.hpp"
#include "state/texture/image_upload.hpp"

namespace softgl::state {

namespace {

// Reads w x h framebuffer pixels at (x, y) into rows of the image at store
// position (x0, y0, z0). False when out of memory.
bool copyRect(Context& ctx, TexImage& im, const InternalFormat& fmt, int x0, int y0, int z0, int x,
              int y, int w, int h) {
  const bool depth = fmt.base == raster::TexBaseFormat::Depth;
  std::vector<float> buf;
  try {
    buf.resize(static_cast<std::size_t>(w) * (depth ? 1u : 4u));
  } catch (const std::bad_alloc&) {
    return false;
  }
  raster::PackLayout l;
  l.alignment = 1;
  for (int j = 0; j < h; ++j) {
    const raster::PixelRect rect{x, y + j, w, 1};
    raster::readPixels(*readFramebufferOf(ctx), rect,
                       depth ? raster::PixelFormat::Depth : raster::PixelFormat::RGBA,
                       raster::PixelType::Float, l, true, buf.data(), &ctx.pixel.transfer);
    storeRow(im, fmt, x0, y0 + j, z0, w, buf.data());
  }
  return true;
}

// Depth texels need a depth buffer to copy from.
bool sourceMissing(const Context& ctx, const InternalFormat& fmt) {
  const raster::Framebuffer* fb = readFramebufferOf(ctx);
  if (fb == nullptr) return true;
  return fmt.base == raster::TexBaseFormat::Depth && fb->depth.bits == 0;
}

}  // namespace

void copyTexImage(Context& ctx, int dims, GLenum target, GLint level, GLenum internalFormat,
                  GLint x, GLint y, GLsizei width, GLsizei height, GLint border) {
  if (rejectInsideBeginEnd(ctx)) return;
  if (dims < 2) height = 1;
  ImageTarget it;
  if (!imageTargetOf(target, dims, false, it)) return ctx.setError(GL_INVALID_ENUM);
  if (level < 0 || level >= maxLevelsOf(it.target)) return ctx.setError(GL_INVALID_VALUE);
  // The numbers 1..4 are not accepted here (§3.8.2).
  const auto fmt =
      internalFormat >= 1 && internalFormat <= 4 ? std::nullopt : internalFormatOf(internalFormat);
  if (!fmt) return ctx.setError(GL_INVALID_VALUE);
  if (border != 0 && border != 1) return ctx.setError(GL_INVALID_VALUE);
  if (!validTextureSize(width, border) || (dims >= 2 && !validTextureSize(height, border)) ||
      (it.target == kTexCube && width != height))
    return ctx.setError(GL_INVALID_VALUE);
  const int maxSize = maxSizeOf(it.target) >> level;
  if (width - 2 * border > maxSize || (dims >= 2 && height - 2 * border > maxSize))
    return ctx.setError(GL_INVALID_VALUE);
  if (fmt->base == raster::TexBaseFormat::Depth && it.target == kTexCube)
    return ctx.setError(GL_INVALID_OPERATION);
  if (sourceMissing(ctx, *fmt)) return ctx.setError(GL_INVALID_OPERATION);
  TextureObject& obj = imageObject(ctx, it);
  TexImage next;
  next.width = width;
  next.height = height;
  next.depth = 1;
  next.border = border;
  next.internalFormat = internalFormat;
  if (!allocateTexels(next, *fmt)) return ctx.setError(GL_OUT_OF_MEMORY);
  if (width > 0 && height > 0 && !copyRect(ctx, next, *fmt, 0, 0, 0, x, y, width, height))
    return ctx.setError(GL_OUT_OF_MEMORY);
  obj.images[static_cast<size_t>(it.face)][static_cast<size_t>(level)] = std::move(next);
  if (obj.params.generateMipmap && level == obj.params.baseLevel) generateMipmaps(obj, it.face);
  ctx.dirty |= kDirtyTexture;
}

void copyTexSubImage(Context& ctx, int dims, GLenum target, GLint level, GLint xoffset,
                     GLint yoffset, GLint zoffset, GLint x, GLint y, GLsizei width,
                     GLsizei height) {
  if (rejectInsideBeginEnd(ctx)) return;
  if (dims < 2) {
    height = 1;
    yoffset = 0;
  }
  if (dims < 3) zoffset = 0;
  SubImageDest dest;
  if (!findSubImage(ctx, dims, target, level, dest) ||
      !placeSubImage(ctx, dims, xoffset, yoffset, zoffset, width, height, 1, dest))
    return;
  if (sourceMissing(ctx, dest.format)) return ctx.setError(GL_INVALID_OPERATION);
  if (width == 0 || height == 0) return;
  if (!copyRect(ctx, *dest.image, dest.format, dest.x0, dest.y0, dest.z0, x, y, width, height))
    return ctx.setError(GL_OUT_OF_MEMORY);
  TextureObject& obj = *dest.object;
  if (obj.params.generateMipmap && level == obj.params.baseLevel)
    generateMipmaps(obj, dest.target.face);
  ctx.dirty |= kDirtyTexture;
}

}  // namespace softgl::state
