// glCopyPixels (GL 1.5 §4.3.3): the source rectangle is read first, so an
// overlapping destination sees the source as it was.
#include <algorithm>
#include <vector>

#include "raster/framebuffer_access.hpp"
#include "raster/pixel_transfer.hpp"
#include "state/pixels/rectangles.hpp"
#include "state/core/gl_checks.hpp"
#include "state/pixels/rect_fragment.hpp"

namespace softgl::state {

namespace {

// The part of the source inside the framebuffer, copied; groups outside it
// make no fragments (their values would be undefined).
class FramebufferSource final : public raster::PixelRectSource {
 public:
  FramebufferSource(const raster::Framebuffer& fb, raster::PixelRectKind kind, int64_t x, int64_t y,
                    int w, int h, const raster::PixelTransfer& transfer, bool clamp)
      : transfer_(transfer), clamp_(clamp) {
    x0_ = std::clamp<int64_t>(x, 0, fb.width());
    y0_ = std::clamp<int64_t>(y, 0, fb.height());
    const int64_t x1 = std::clamp<int64_t>(x + w, 0, fb.width());
    const int64_t y1 = std::clamp<int64_t>(y + h, 0, fb.height());
    w_ = static_cast<int>(std::max<int64_t>(x1 - x0_, 0));
    h_ = static_cast<int>(std::max<int64_t>(y1 - y0_, 0));
    dx_ = x0_ - x;  // group column of the first copied pixel
    dy_ = y0_ - y;
    const std::size_t n = static_cast<std::size_t>(w_) * static_cast<std::size_t>(h_);
    if (kind == raster::PixelRectKind::Color) rgba_.resize(4 * n);
    if (kind == raster::PixelRectKind::Depth) depth_.resize(n);
    if (kind == raster::PixelRectKind::Stencil) index_.resize(n);
    for (int j = 0; j < h_; ++j)
      for (int i = 0; i < w_; ++i) {
        const int px = static_cast<int>(x0_) + i, py = static_cast<int>(y0_) + j;
        const std::size_t at = static_cast<std::size_t>(j) * static_cast<std::size_t>(w_) +
                               static_cast<std::size_t>(i);
        if (!rgba_.empty()) {
          const std::array<float, 4> c = raster::readColor(fb, px, py);
          std::copy(c.begin(), c.end(), &rgba_[4 * at]);
        } else if (!depth_.empty()) {
          depth_[at] = fb.depth.bits > 0 ? static_cast<double>(raster::readDepthRaw(fb, px, py)) /
                                               static_cast<double>(fb.depth.maxValue())
                                         : 0.0;
        } else if (!index_.empty()) {
          const std::size_t f =
              static_cast<std::size_t>(py) * static_cast<std::size_t>(fb.width()) +
              static_cast<std::size_t>(px);
          index_[at] = f < fb.stencil.values.size() ? fb.stencil.values[f] : 0u;
        }
      }
  }

  void fetch(int row, int64_t first, int count, raster::PixelGroups& out) override {
    const int64_t j = row - dy_;
    for (int k = 0; k < count; ++k) {
      const int64_t i = first + k - dx_;
      const bool inside = j >= 0 && j < h_ && i >= 0 && i < w_;
      out.keep[k] = inside;
      const std::size_t at = inside ? static_cast<std::size_t>(j) * static_cast<std::size_t>(w_) +
                                          static_cast<std::size_t>(i)
                                    : 0;
      const auto kk = static_cast<std::size_t>(k);
      if (out.rgba) {
        for (std::size_t c = 0; c < 4; ++c)
          out.rgba[4 * kk + c] = inside ? rgba_[4 * at + c] : 0.0f;
      } else if (out.depth) {
        out.depth[kk] = inside ? depth_[at] : 0.0;
      } else if (out.index) {
        out.index[kk] = inside ? index_[at] : 0u;
      }
    }
    const auto n = static_cast<std::size_t>(count);
    if (out.rgba) {
      if (!transfer_.colorIsIdentity()) raster::transferColor(transfer_, out.rgba, n);
      if (clamp_) clampColors(out.rgba, n);
    } else if (out.depth) {
      const auto scale = static_cast<double>(transfer_.depthScale);
      const auto bias = static_cast<double>(transfer_.depthBias);
      for (std::size_t i = 0; i < n; ++i)
        out.depth[i] = std::clamp(out.depth[i] * scale + bias, 0.0, 1.0);
    } else if (out.index) {
      raster::transferIndex(transfer_, true, out.index, n);
    }
  }

 private:
  const raster::PixelTransfer& transfer_;
  bool clamp_;
  int64_t x0_ = 0, y0_ = 0, dx_ = 0, dy_ = 0;
  int w_ = 0, h_ = 0;
  std::vector<float> rgba_;
  std::vector<double> depth_;
  std::vector<uint32_t> index_;
};

}  // namespace

void copyPixels(Context& ctx, GLint x, GLint y, GLsizei width, GLsizei height, GLenum type) {
  if (rejectInsideBeginEnd(ctx)) return;
  if (width < 0 || height < 0) return ctx.setError(GL_INVALID_VALUE);
  raster::PixelRectKind kind = raster::PixelRectKind::Color;
  const raster::Framebuffer* fb = readFramebufferOf(ctx);  // the source
  switch (type) {
    case GL_COLOR:
      break;
    case GL_DEPTH:
      kind = raster::PixelRectKind::Depth;
      if ((fb ? fb->depth.bits : ctx.config.depthBits) == 0)
        return ctx.setError(GL_INVALID_OPERATION);
      break;
    case GL_STENCIL:
      kind = raster::PixelRectKind::Stencil;
      if ((fb ? fb->stencil.bits : ctx.config.stencilBits) == 0)
        return ctx.setError(GL_INVALID_OPERATION);
      break;
    default:
      return ctx.setError(GL_INVALID_ENUM);
  }
  const RasterPosition& rp = ctx.pixel.rasterPos;
  if (!rp.valid || !drawsPixelRect(ctx, GL_COPY_PIXEL_TOKEN)) return;
  if (width == 0 || height == 0 || !fb || !ctx.framebuffer) return;
  FramebufferSource src(*fb, kind, x, y, width, height, ctx.pixel.transfer, fb->color.clampFloat);
  raster::PixelRectDraw d;
  d.kind = kind;
  d.x = rp.window[0];
  d.y = rp.window[1];
  d.zoomX = ctx.pixel.zoomX;
  d.zoomY = ctx.pixel.zoomY;
  d.width = width;
  d.height = height;
  d.useKeep = true;
  d.fragment = rasterFragment(rp);
  d.stencilWriteMask = ctx.stencil.writeMask;
  drawPixelRect(ctx, d, src);
}

}  // namespace softgl::state
