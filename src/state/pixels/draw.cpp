#include <algorithm>
#include <optional>
#include <vector>

#include "raster/pixel_transfer.hpp"
#include "state/pixels/rectangles.hpp"
#include "state/core/gl_checks.hpp"
#include "state/pixels/formats.hpp"
#include "state/pixels/rect_fragment.hpp"

namespace softgl::state {

namespace {

using raster::PixelFormat;
using raster::PixelType;

// What a glDrawPixels format unpacks to.
enum class Groups : uint8_t { Color, ColorIndex, Depth, Stencil };

// Groups of client memory, unpacked a run at a time and put through the
// pixel transfer operations (§3.6.5) up to the final conversion.
class UnpackSource final : public raster::PixelRectSource {
 public:
  UnpackSource(Groups g, PixelFormat f, std::optional<PixelType> t, const PixelImage& img, int w,
               int h, const raster::PixelTransfer& transfer, bool clampColor)
      : groups_(g),
        format_(f),
        type_(t),
        img_(img),
        w_(w),
        h_(h),
        transfer_(transfer),
        clamp_(clampColor) {}

  void fetch(int row, int64_t first, int count, raster::PixelGroups& out) override {
    const auto n = static_cast<std::size_t>(count);
    if (groups_ == Groups::Color) {
      const raster::UnpackRun r =
          raster::unpackRun(format_, *type_, img_.layout, w_, h_, row, first, img_.data);
      raster::unpackColor(format_, *type_, r.layout, count, 1, 1, r.data, out.rgba);
      if (!transfer_.colorIsIdentity()) raster::transferColor(transfer_, out.rgba, n);
      if (clamp_) clampColors(out.rgba, n);
      return;
    }
    if (groups_ == Groups::Depth) {
      const raster::UnpackRun r =
          raster::unpackRun(format_, *type_, img_.layout, w_, h_, row, first, img_.data);
      depth_.resize(n);
      raster::unpackDepth(*type_, r.layout, count, 1, r.data, depth_.data());
      raster::transferDepth(transfer_, depth_.data(), n);
      for (std::size_t i = 0; i < n; ++i)  // final conversion: clamped (NaN as 0)
        out.depth[i] = depth_[i] > 0.0f ? (depth_[i] < 1.0f ? double{depth_[i]} : 1.0) : 0.0;
      return;
    }
    index_.resize(n);
    raster::unpackIndexRun(type_, img_.layout, w_, h_, 0, row, first, count, img_.data, bits_,
                           index_.data());
    if (groups_ == Groups::ColorIndex)
      return raster::colorIndexToRgba(transfer_, index_.data(), n, out.rgba);
    raster::transferIndex(transfer_, true, index_.data(), n);
    std::copy(index_.begin(), index_.end(), out.index);
  }

 private:
  Groups groups_;
  PixelFormat format_;
  std::optional<PixelType> type_;  // nullopt: GL_BITMAP
  const PixelImage& img_;
  int w_, h_;
  const raster::PixelTransfer& transfer_;
  bool clamp_;
  std::vector<float> depth_;
  std::vector<uint32_t> index_;
  std::vector<uint8_t> bits_;
};

int depthBits(const Context& ctx) {
  return ctx.framebuffer ? ctx.framebuffer->depth.bits : ctx.config.depthBits;
}
int stencilBits(const Context& ctx) {
  return ctx.framebuffer ? ctx.framebuffer->stencil.bits : ctx.config.stencilBits;
}

}  // namespace

void drawPixels(Context& ctx, GLsizei width, GLsizei height, GLenum format, GLenum type,
                const PixelImage& image) {
  if (rejectInsideBeginEnd(ctx)) return;
  if (width < 0 || height < 0) return ctx.setError(GL_INVALID_VALUE);
  const bool colorIndex = format == GL_COLOR_INDEX;
  const std::optional<PixelFormat> f = colorIndex ? PixelFormat::Stencil : pixelFormatOf(format);
  const std::optional<PixelType> t = pixelTypeOf(type);
  const bool bitmap = type == GL_BITMAP;
  if (!f || (!t && !bitmap)) return ctx.setError(GL_INVALID_ENUM);
  if (bitmap && !colorIndex && *f != PixelFormat::Stencil) return ctx.setError(GL_INVALID_ENUM);
  if (t && raster::isPackedType(*t) && (colorIndex || !packedFormatMatches(*f, *t)))
    return ctx.setError(GL_INVALID_OPERATION);
  if (*f == PixelFormat::Depth && depthBits(ctx) == 0) return ctx.setError(GL_INVALID_OPERATION);
  if (!colorIndex && *f == PixelFormat::Stencil && stencilBits(ctx) == 0)
    return ctx.setError(GL_INVALID_OPERATION);
  if (image.outOfMemory) return ctx.setError(GL_OUT_OF_MEMORY);
  // An invalid raster position makes the command a no-op, not an error.
  const RasterPosition& rp = ctx.pixel.rasterPos;
  if (!rp.valid || !drawsPixelRect(ctx, GL_DRAW_PIXEL_TOKEN)) return;
  if (width == 0 || height == 0 || !image.data || !ctx.framebuffer) return;

  const Groups g = colorIndex                   ? Groups::ColorIndex
                   : *f == PixelFormat::Depth   ? Groups::Depth
                   : *f == PixelFormat::Stencil ? Groups::Stencil
                                                : Groups::Color;
  raster::PixelRectDraw d;
  d.kind = g == Groups::Depth     ? raster::PixelRectKind::Depth
           : g == Groups::Stencil ? raster::PixelRectKind::Stencil
                                  : raster::PixelRectKind::Color;
  d.x = rp.window[0];
  d.y = rp.window[1];
  d.zoomX = ctx.pixel.zoomX;
  d.zoomY = ctx.pixel.zoomY;
  d.width = width;
  d.height = height;
  d.fragment = rasterFragment(rp);
  d.stencilWriteMask = ctx.stencil.writeMask;
  UnpackSource src(g, *f, t, image, width, height, ctx.pixel.transfer,
                   ctx.framebuffer->color.clampFloat);
  drawPixelRect(ctx, d, src);
}

}  // namespace softgl::state
