#include "state/texture/image_upload.hpp"

#include <algorithm>
#include <new>
#include <vector>

#include "raster/pixel_transfer.hpp"
#include "raster/pixel_unpack.hpp"

namespace softgl::state {

namespace {

std::size_t texelCount(const TexImage& im) {
  return static_cast<std::size_t>(im.width) * static_cast<std::size_t>(im.height) *
         static_cast<std::size_t>(im.depth);
}

std::size_t offsetOf(const TexImage& im, int x, int y, int z) {
  return (static_cast<std::size_t>(z) * static_cast<std::size_t>(im.height) +
          static_cast<std::size_t>(y)) *
             static_cast<std::size_t>(im.width) +
         static_cast<std::size_t>(x);
}

// Rows are unpacked in bands so that the float scratch stays small.
constexpr int kBandTexels = 16384;

}  // namespace

bool allocateTexels(TexImage& im, const InternalFormat& fmt) {
  try {
    const std::size_t n = texelCount(im);
    if (fmt.base == raster::TexBaseFormat::Depth) {
      im.texels.depth.assign(n, 0.0f);
      im.texels.rgba.clear();
    } else {
      im.texels.rgba.assign(4 * n, 0);
      im.texels.depth.clear();
    }
    return true;
  } catch (const std::bad_alloc&) {
    im.texels = {};
    return false;
  }
}

void storeRow(TexImage& im, const InternalFormat& fmt, int x0, int y, int z, int n,
              const float* values) {
  const std::size_t at = offsetOf(im, x0, y, z);
  if (fmt.base == raster::TexBaseFormat::Depth) {
    float* out = im.texels.depth.data() + at;
    for (int i = 0; i < n; ++i) {
      const float v = values[i];
      out[i] = v == v ? std::clamp(v, 0.0f, 1.0f) : 0.0f;
    }
  } else {
    storeTexels(fmt, values, static_cast<std::size_t>(n), im.texels.rgba.data() + 4 * at);
  }
}

namespace {

// Colour indices, a row at a time (the index unpack reads runs of a row).
bool uploadIndexTexels(Context& ctx, TexImage& im, const InternalFormat& fmt, int x0, int y0,
                       int z0, int w, int h, int d, const TexPixels& px, const TexSource& src) {
  std::vector<uint32_t> index;
  std::vector<uint8_t> bits;
  std::vector<float> rgba;
  try {
    index.resize(static_cast<std::size_t>(w));
    bits.resize(px.type ? 0 : static_cast<std::size_t>(w));
    rgba.resize(4 * static_cast<std::size_t>(w));
  } catch (const std::bad_alloc&) {
    return false;
  }
  for (int k = 0; k < d; ++k)
    for (int j = 0; j < h; ++j) {
      raster::unpackIndexRun(px.type, src.layout, w, h, k, j, 0, w, src.data, bits, index.data());
      raster::colorIndexToRgba(ctx.pixel.transfer, index.data(), index.size(), rgba.data());
      storeRow(im, fmt, x0, y0 + j, z0 + k, w, rgba.data());
    }
  return true;
}

}  // namespace

bool uploadTexels(Context& ctx, TexImage& im, const InternalFormat& fmt, int x0, int y0, int z0,
                  int w, int h, int d, const TexPixels& px, const TexSource& src) {
  if (px.colorIndex) return uploadIndexTexels(ctx, im, fmt, x0, y0, z0, w, h, d, px, src);
  const bool depth = fmt.base == raster::TexBaseFormat::Depth;
  const raster::PixelFormat pf = px.format;
  const raster::PixelType pt = *px.type;
  const int band = std::max(1, std::min(h, kBandTexels / std::max(w, 1)));
  std::vector<float> scratch;
  try {
    scratch.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(band) *
                   (depth ? 1u : 4u));
  } catch (const std::bad_alloc&) {
    return false;
  }
  const raster::PixelTransfer& transfer = ctx.pixel.transfer;
  for (int k = 0; k < d; ++k) {
    for (int j0 = 0; j0 < h; j0 += band) {
      const int rows = std::min(band, h - j0);
      // The band as its own rectangle: skip the rows and images before it.
      raster::UnpackLayout l = src.layout;
      if (l.rowLength == 0) l.rowLength = w;
      if (l.imageHeight == 0) l.imageHeight = h;
      l.skipRows += j0;
      l.skipImages += k;
      if (depth) {
        raster::unpackDepth(pt, l, w, rows, src.data, scratch.data());
        raster::transferDepth(transfer, scratch.data(),
                              static_cast<std::size_t>(w) * static_cast<std::size_t>(rows));
      } else {
        raster::unpackColor(pf, pt, l, w, rows, 1, src.data, scratch.data());
        raster::transferColor(transfer, scratch.data(),
                              static_cast<std::size_t>(w) * static_cast<std::size_t>(rows));
      }
      for (int j = 0; j < rows; ++j)
        storeRow(im, fmt, x0, y0 + j0 + j, z0 + k, w,
                 scratch.data() +
                     static_cast<std::size_t>(j) * static_cast<std::size_t>(w) * (depth ? 1u : 4u));
    }
  }
  return true;
}

bool findSubImage(Context& ctx, int dims, GLenum target, GLint level, SubImageDest& out) {
  if (!imageTargetOf(target, dims, false, out.target)) {
    ctx.setError(GL_INVALID_ENUM);
    return false;
  }
  if (level < 0 || level >= maxLevelsOf(out.target.target)) {
    ctx.setError(GL_INVALID_VALUE);
    return false;
  }
  out.object = &imageObject(ctx, out.target);
  out.image = &out.object->images[static_cast<size_t>(out.target.face)][static_cast<size_t>(level)];
  const TexImage& im = *out.image;
  const auto fmt = internalFormatOf(im.internalFormat);
  if (!im.defined() || !fmt) {
    ctx.setError(GL_INVALID_OPERATION);
    return false;
  }
  out.format = *fmt;
  return true;
}

bool placeSubImage(Context& ctx, int dims, GLint xoffset, GLint yoffset, GLint zoffset, GLsizei w,
                   GLsizei h, GLsizei d, SubImageDest& out) {
  const TexImage& im = *out.image;
  const int b = im.border;
  const int64_t x0 = int64_t{xoffset} + b, y0 = dims >= 2 ? int64_t{yoffset} + b : 0,
                z0 = dims >= 3 ? int64_t{zoffset} + b : 0;
  if (w < 0 || h < 0 || d < 0 || x0 < 0 || y0 < 0 || z0 < 0 || x0 + w > im.width ||
      y0 + h > im.height || z0 + d > im.depth) {
    ctx.setError(GL_INVALID_VALUE);
    return false;
  }
  out.x0 = static_cast<int>(x0);
  out.y0 = static_cast<int>(y0);
  out.z0 = static_cast<int>(z0);
  return true;
}

}  // namespace softgl::state
