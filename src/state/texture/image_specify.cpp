// glTexImage1D/2D/3D and glTexSubImage1D/2D/3D (GL 1.5 §3.8.1-3.8.2): checks,
// allocation, unpack and pixel transfer into the store, mipmap generation.
#include <algorithm>
#include <climits>
#include <cstring>
#include <new>

#include <GL/glext.h>

#include "raster/pixel_transfer.hpp"
#include "state/core/gl_checks.hpp"
#include "state/pixels/formats.hpp"
#include "state/texture/commands.hpp"
#include "state/texture/internal_formats.hpp"
#include "state/texture/image_upload.hpp"

namespace softgl::state {

TexSource texSource(Context& ctx, GLsizei w, GLsizei h, GLsizei d, GLenum format, GLenum type,
                    const void* data) {
  TexSource src;
  src.data = data;
  src.layout = unpackLayout(ctx.pixelStore.unpack);
  if (!ctx.lists.compiling || data == nullptr || w <= 0 || h <= 0 || d <= 0) return src;
  // GL 1.5 §5.4: the client image is read when the command is compiled.
  std::size_t n = 0;
  if (type == GL_BITMAP) {
    // The d images of a bitmap lie imageHeight rows apart: one tall bitmap.
    raster::UnpackLayout l = src.layout;
    const int64_t rows = l.imageHeight > 0 ? l.imageHeight : h;
    const auto toInt = [](int64_t v) { return static_cast<int>(std::min<int64_t>(v, INT_MAX)); };
    l.skipRows = toInt(l.skipRows + l.skipImages * rows);
    n = raster::bitmapExtent(l, w, toInt((d - 1) * rows + h));
  } else {
    // GL_COLOR_INDEX unpacks as one index per group, as GL_STENCIL_INDEX does.
    const auto f = format == GL_COLOR_INDEX ? raster::PixelFormat::Stencil : pixelFormatOf(format);
    const auto t = pixelTypeOf(type);
    if (!f || !t) return src;  // the command reports the enum when it runs
    n = raster::unpackExtent(*f, *t, src.layout, w, h, d);
  }
  try {
    auto copy = std::make_shared<std::vector<uint8_t>>(static_cast<const uint8_t*>(data),
                                                       static_cast<const uint8_t*>(data) + n);
    src.data = copy->data();
    src.copy = std::move(copy);
  } catch (const std::bad_alloc&) {
    src.data = nullptr;
    src.outOfMemory = true;
  }
  return src;
}

// Shared checks of glTexImage*: target, level, internal format, border and
// size (§3.8.1). Returns false after setting the error.
static bool checkImage(Context& ctx, int dims, GLenum target, GLint level, GLint internalFormat,
                       GLsizei w, GLsizei h, GLsizei d, GLint border, ImageTarget& it,
                       InternalFormat& fmt) {
  if (!imageTargetOf(target, dims, true, it)) {
    ctx.setError(GL_INVALID_ENUM);
    return false;
  }
  if (level < 0 || level >= maxLevelsOf(it.target)) {
    ctx.setError(GL_INVALID_VALUE);
    return false;
  }
  const auto f = internalFormatOf(static_cast<GLenum>(internalFormat));
  if (!f) {
    ctx.setError(GL_INVALID_VALUE);
    return false;
  }
  fmt = *f;
  if (border != 0 && border != 1) {
    ctx.setError(GL_INVALID_VALUE);
    return false;
  }
  if (!validTextureSize(w, border) || (dims >= 2 && !validTextureSize(h, border)) ||
      (dims >= 3 && !validTextureSize(d, border)) || (it.target == kTexCube && w != h)) {
    ctx.setError(GL_INVALID_VALUE);
    return false;
  }
  // Depth textures are 1D or 2D (GL 1.4 §3.8.1).
  if (fmt.base == raster::TexBaseFormat::Depth && it.target != kTex1D && it.target != kTex2D) {
    ctx.setError(GL_INVALID_OPERATION);
    return false;
  }
  return true;
}

// The format/type checks shared by glTexImage and glTexSubImage (§3.8.1 and
// §3.6.4: GL_BITMAP only with GL_COLOR_INDEX, the packed types only with the
// formats of their components, GL_STENCIL_INDEX never).
static bool checkFormatType(Context& ctx, GLenum format, GLenum type, bool depthInternal,
                            TexPixels& px) {
  px.colorIndex = format == GL_COLOR_INDEX;
  const auto f = px.colorIndex ? raster::PixelFormat::Stencil : pixelFormatOf(format);
  const auto t = pixelTypeOf(type);
  const bool bitmap = type == GL_BITMAP;
  if (!f || (!t && !(bitmap && px.colorIndex)) ||
      (!px.colorIndex && *f == raster::PixelFormat::Stencil)) {
    ctx.setError(GL_INVALID_ENUM);
    return false;
  }
  if (t && raster::isPackedType(*t) && (px.colorIndex || !packedFormatMatches(*f, *t))) {
    ctx.setError(GL_INVALID_OPERATION);
    return false;
  }
  if ((*f == raster::PixelFormat::Depth) != depthInternal) {
    ctx.setError(GL_INVALID_OPERATION);
    return false;
  }
  px.format = *f;
  px.type = t;
  return true;
}

void texImage(Context& ctx, int dims, GLenum target, GLint level, GLint internalFormat,
              GLsizei width, GLsizei height, GLsizei depth, GLint border, GLenum format,
              GLenum type, const TexSource& src) {
  if (rejectInsideBeginEnd(ctx)) return;
  if (dims < 2) height = 1;
  if (dims < 3) depth = 1;
  ImageTarget it;
  InternalFormat fmt;
  if (!checkImage(ctx, dims, target, level, internalFormat, width, height, depth, border, it, fmt))
    return;
  TexPixels px;
  if (!checkFormatType(ctx, format, type, fmt.base == raster::TexBaseFormat::Depth, px)) return;
  if (src.outOfMemory) return ctx.setError(GL_OUT_OF_MEMORY);
  TextureObject& obj = imageObject(ctx, it);
  const int maxSize = maxSizeOf(it.target) >> level;
  const bool tooLarge = width - 2 * border > maxSize ||
                        (dims >= 2 && height - 2 * border > maxSize) ||
                        (dims >= 3 && depth - 2 * border > maxSize);
  TexImage& im = obj.images[static_cast<size_t>(it.face)][static_cast<size_t>(level)];
  if (it.proxy) {
    // A proxy only answers whether the image would fit (§3.8.1).
    const int faces = it.target == kTexCube ? 6 : 1;
    for (int f = 0; f < faces; ++f) {
      TexImage& pim = obj.images[static_cast<size_t>(f)][static_cast<size_t>(level)];
      pim = TexImage{};
      if (!tooLarge) {
        pim.width = width;
        pim.height = height;
        pim.depth = depth;
        pim.border = border;
        pim.internalFormat = static_cast<GLenum>(internalFormat);
      }
    }
    return;
  }
  if (tooLarge) return ctx.setError(GL_INVALID_VALUE);
  TexImage next;
  next.width = width;
  next.height = height;
  next.depth = depth;
  next.border = border;
  next.internalFormat = static_cast<GLenum>(internalFormat);
  if (!allocateTexels(next, fmt)) return ctx.setError(GL_OUT_OF_MEMORY);
  if (src.data != nullptr && width > 0 && height > 0 && depth > 0) {
    if (!uploadTexels(ctx, next, fmt, 0, 0, 0, width, height, depth, px, src))
      return ctx.setError(GL_OUT_OF_MEMORY);
  }
  im = std::move(next);
  if (obj.params.generateMipmap && level == obj.params.baseLevel) generateMipmaps(obj, it.face);
  ctx.dirty |= kDirtyTexture;
}

void texSubImage(Context& ctx, int dims, GLenum target, GLint level, GLint xoffset, GLint yoffset,
                 GLint zoffset, GLsizei width, GLsizei height, GLsizei depth, GLenum format,
                 GLenum type, const TexSource& src) {
  if (rejectInsideBeginEnd(ctx)) return;
  if (dims < 2) {
    height = 1;
    yoffset = 0;
  }
  if (dims < 3) {
    depth = 1;
    zoffset = 0;
  }
  SubImageDest dest;
  if (!findSubImage(ctx, dims, target, level, dest)) return;
  TexPixels px;
  if (!checkFormatType(ctx, format, type, dest.format.base == raster::TexBaseFormat::Depth, px) ||
      !placeSubImage(ctx, dims, xoffset, yoffset, zoffset, width, height, depth, dest))
    return;
  if (src.outOfMemory) return ctx.setError(GL_OUT_OF_MEMORY);
  if (src.data == nullptr || width == 0 || height == 0 || depth == 0) return;
  if (!uploadTexels(ctx, *dest.image, dest.format, dest.x0, dest.y0, dest.z0, width, height, depth,
                    px, src))
    return ctx.setError(GL_OUT_OF_MEMORY);
  TextureObject& obj = *dest.object;
  if (obj.params.generateMipmap && level == obj.params.baseLevel)
    generateMipmaps(obj, dest.target.face);
  ctx.dirty |= kDirtyTexture;
}

}  // namespace softgl::state
