// GL_GENERATE_MIPMAP (GL 1.4 §3.8.8): levels base+1 .. q rebuilt from the base
// level with a box filter (the 2x2(x2) mean of the finer level), each level
// quantized to the internal format like an uploaded image. Border texels of
// generated levels are left at zero (GL leaves the filter to the implementation).
#include <algorithm>
#include <vector>

#include "state/texture.hpp"
#include "state/texture_upload.hpp"

namespace softgl::state {

namespace {

// Texel channel values of `src` at interior (i, j, k) as floats.
void texelAt(const TexImage& im, bool depth, int i, int j, int k, float* out) {
  const int b = im.border;
  const int by = im.height > 1 || b == 0 ? b : 0;  // 1D images have no border rows
  const int bz = im.depth > 1 || b == 0 ? b : 0;
  const std::size_t at = (static_cast<std::size_t>(k + bz) * static_cast<std::size_t>(im.height) +
                          static_cast<std::size_t>(j + by)) *
                             static_cast<std::size_t>(im.width) +
                         static_cast<std::size_t>(i + b);
  if (depth) {
    out[0] = im.texels.depth[at];
  } else {
    for (int c = 0; c < 4; ++c)
      out[c] = static_cast<float>(im.texels.rgba[4 * at + static_cast<std::size_t>(c)]) / 255.0f;
  }
}

}  // namespace

void generateMipmaps(TextureObject& obj, int face) {
  const int base = obj.params.baseLevel;
  const int q = std::min(lastMipLevel(obj), maxLevelsOf(obj.target) - 1);
  auto& levels = obj.images[static_cast<size_t>(face)];
  const auto fmt = internalFormatOf(levels[static_cast<size_t>(base)].internalFormat);
  if (!fmt || !levels[static_cast<size_t>(base)].defined()) return;
  const bool depth = fmt->base == raster::TexBaseFormat::Depth;
  const int nc = depth ? 1 : 4;
  for (int l = base; l < q; ++l) {
    const TexImage& src = levels[static_cast<size_t>(l)];
    const int b = src.border;
    const int sw = src.width - 2 * b;
    const int sh = obj.target == kTex1D ? 1 : src.height - 2 * b;
    const int sd = obj.target == kTex3D ? src.depth - 2 * b : 1;
    const int dw = std::max(sw / 2, 1), dh = std::max(sh / 2, 1), dd = std::max(sd / 2, 1);
    TexImage dst;
    dst.border = b;
    dst.width = dw + 2 * b;
    dst.height = obj.target == kTex1D ? 1 : dh + 2 * b;
    dst.depth = obj.target == kTex3D ? dd + 2 * b : 1;
    dst.internalFormat = src.internalFormat;
    if (!allocateTexels(dst, *fmt)) return;
    std::vector<float> row(static_cast<std::size_t>(dw * nc));
    const int fx = sw > 1 ? 2 : 1, fy = sh > 1 ? 2 : 1, fz = sd > 1 ? 2 : 1;
    const float inv = 1.0f / static_cast<float>(fx * fy * fz);
    for (int k = 0; k < dd; ++k) {
      for (int j = 0; j < dh; ++j) {
        for (int i = 0; i < dw; ++i) {
          float acc[4] = {0, 0, 0, 0}, t[4];
          for (int z = 0; z < fz; ++z)
            for (int y = 0; y < fy; ++y)
              for (int x = 0; x < fx; ++x) {
                texelAt(src, depth, i * fx + x, j * fy + y, k * fz + z, t);
                for (int c = 0; c < nc; ++c) acc[c] += t[c];
              }
          for (int c = 0; c < nc; ++c) row[static_cast<std::size_t>(i * nc + c)] = acc[c] * inv;
        }
        const int by = obj.target == kTex1D ? 0 : b, bz = obj.target == kTex3D ? b : 0;
        storeRow(dst, *fmt, b, j + by, k + bz, dw, row.data());
      }
    }
    levels[static_cast<size_t>(l + 1)] = std::move(dst);
  }
}

}  // namespace softgl::state
