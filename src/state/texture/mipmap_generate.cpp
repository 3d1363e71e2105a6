// GL_GENERATE_MIPMAP (GL 1.4 §3.8.8): levels base+1 .. q rebuilt from the base
// level with a box filter (the 2x2(x2) mean of the finer level), each level
// quantized to the internal format like an uploaded image. The derived arrays
// keep the base level's border width (§3.8.8: they are computed from the
// level-base array, border included): a border texel is the mean of the border
// texels of the finer level along the edge (2, or 2x2 on a 3D face), a corner
// the finer level's corner.
#include <algorithm>
#include <vector>

#include "state/texture/commands.hpp"
#include "state/texture/image_upload.hpp"

namespace softgl::state {

namespace {

// Texel channel values of `im` at store position (x, y, z), border included.
void texelAt(const TexImage& im, bool depth, int x, int y, int z, float* out) {
  const std::size_t at = (static_cast<std::size_t>(z) * static_cast<std::size_t>(im.height) +
                          static_cast<std::size_t>(y)) *
                             static_cast<std::size_t>(im.width) +
                         static_cast<std::size_t>(x);
  if (depth) {
    out[0] = im.texels.depth[at];
  } else {
    for (int c = 0; c < 4; ++c)
      out[c] = static_cast<float>(im.texels.rgba[4 * at + static_cast<std::size_t>(c)]) / 255.0f;
  }
}

// The finer level's texels (store positions first .. first + count - 1) along
// one axis that store position d of the derived level filters: a border from
// the border, interior texel i from 2i and 2i + 1 (from i alone when the finer
// interior is 1 wide, factor 1).
struct AxisSpan {
  int first, count;
};
AxisSpan sourceSpan(int d, int dstSize, int srcSize, int border, int factor) {
  if (border > 0 && d == 0) return {0, 1};
  if (border > 0 && d == dstSize - 1) return {srcSize - 1, 1};
  return {border + (d - border) * factor, factor};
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
    // Borders along the image's own dimensions only (1D: none in y; 2D and cube: none in z).
    const int by = obj.target == kTex1D ? 0 : b, bz = obj.target == kTex3D ? b : 0;
    const int sw = src.width - 2 * b, sh = src.height - 2 * by, sd = src.depth - 2 * bz;
    const int dw = std::max(sw / 2, 1), dh = std::max(sh / 2, 1), dd = std::max(sd / 2, 1);
    TexImage dst;
    dst.border = b;
    dst.width = dw + 2 * b;
    dst.height = dh + 2 * by;
    dst.depth = dd + 2 * bz;
    dst.internalFormat = src.internalFormat;
    if (!allocateTexels(dst, *fmt)) return;
    std::vector<float> row(static_cast<std::size_t>(dst.width * nc));
    const int fx = sw > 1 ? 2 : 1, fy = sh > 1 ? 2 : 1, fz = sd > 1 ? 2 : 1;
    for (int z = 0; z < dst.depth; ++z) {
      const AxisSpan sz = sourceSpan(z, dst.depth, src.depth, bz, fz);
      for (int y = 0; y < dst.height; ++y) {
        const AxisSpan sy = sourceSpan(y, dst.height, src.height, by, fy);
        for (int x = 0; x < dst.width; ++x) {
          const AxisSpan sx = sourceSpan(x, dst.width, src.width, b, fx);
          float acc[4] = {0, 0, 0, 0}, t[4];
          for (int k = 0; k < sz.count; ++k)
            for (int j = 0; j < sy.count; ++j)
              for (int i = 0; i < sx.count; ++i) {
                texelAt(src, depth, sx.first + i, sy.first + j, sz.first + k, t);
                for (int c = 0; c < nc; ++c) acc[c] += t[c];
              }
          const float inv = 1.0f / static_cast<float>(sx.count * sy.count * sz.count);
          for (int c = 0; c < nc; ++c) row[static_cast<std::size_t>(x * nc + c)] = acc[c] * inv;
        }
        storeRow(dst, *fmt, 0, y, z, dst.width, row.data());
      }
    }
    levels[static_cast<size_t>(l + 1)] = std::move(dst);
  }
}

}  // namespace softgl::state
