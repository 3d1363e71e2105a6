// glBitmap (GL 1.5 §3.7): a fragment with the raster position's values for
// each 1 bit, the bitmap's origin at the raster position; then the raster
// position moves by (xmove, ymove).
#include <cmath>
#include <vector>

#include "state/pixels/rectangles.hpp"
#include "state/core/gl_checks.hpp"
#include "state/pixels/rect_fragment.hpp"

namespace softgl::state {

namespace {

class BitmapSource final : public raster::PixelRectSource {
 public:
  BitmapSource(const PixelImage& img, int w) : img_(img), w_(w) {}
  void fetch(int row, int64_t first, int count, raster::PixelGroups& out) override {
    const raster::UnpackRun r = raster::bitmapRun(img_.layout, w_, row, first, img_.data);
    raster::unpackBitmap(r.layout, count, 1, r.data, out.keep);
  }

 private:
  const PixelImage& img_;
  int w_;
};

}  // namespace

void bitmap(Context& ctx, GLsizei width, GLsizei height, GLfloat xorig, GLfloat yorig,
            GLfloat xmove, GLfloat ymove, const PixelImage& image) {
  if (rejectInsideBeginEnd(ctx)) return;
  if (width < 0 || height < 0) return ctx.setError(GL_INVALID_VALUE);
  if (image.outOfMemory) return ctx.setError(GL_OUT_OF_MEMORY);
  RasterPosition& rp = ctx.pixel.rasterPos;
  if (!rp.valid) return;
  const bool draw =
      drawsPixelRect(ctx, GL_BITMAP_TOKEN);  // the raster position moves in every mode
  if (draw && width > 0 && height > 0 && image.data && ctx.framebuffer) {
    raster::PixelRectDraw d;
    d.kind = raster::PixelRectKind::Constant;
    // The lower left corner is the pixel floor(raster position - origin).
    d.x = std::floor(static_cast<double>(rp.window[0]) - static_cast<double>(xorig));
    d.y = std::floor(static_cast<double>(rp.window[1]) - static_cast<double>(yorig));
    d.width = width;
    d.height = height;
    d.useKeep = true;
    d.fragment = rasterFragment(rp);
    BitmapSource src(image, width);
    drawPixelRect(ctx, d, src);
  }
  rp.window[0] += xmove;
  rp.window[1] += ymove;
}

}  // namespace softgl::state
