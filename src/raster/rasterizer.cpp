// Plan selection for the rasterizer: clip rectangle and fragment chains.
#include "raster/rasterizer.hpp"

#include <algorithm>

#include "raster/fragment_ops_stages.hpp"
#include "raster/fragment_stages.hpp"

namespace softgl::raster {

void Rasterizer::begin(const PrimitivePlan& prim, const FragmentPlan& frag, Framebuffer& fb) {
  prim_ = prim;
  frag_ = frag;
  fb_ = &fb;
  clip_ = {0, 0, fb.color.base ? std::max(fb.width(), 0) : 0, std::max(fb.height(), 0)};
  if (frag.scissorTest) {
    const int64_t x0 = std::max<int64_t>(clip_.x, frag.scissor.x);
    const int64_t y0 = std::max<int64_t>(clip_.y, frag.scissor.y);
    const int64_t x1 = std::min<int64_t>(clip_.w, int64_t{frag.scissor.x} + frag.scissor.w);
    const int64_t y1 = std::min<int64_t>(clip_.h, int64_t{frag.scissor.y} + frag.scissor.h);
    clip_ = {static_cast<int>(x0), static_cast<int>(y0),
             static_cast<int>(std::max<int64_t>(x1 - x0, 0)),
             static_cast<int>(std::max<int64_t>(y1 - y0, 0))};
  }
  fctx_.fb = &fb;
  fctx_.ops = &frag_.ops;
  fctx_.target = firstDrawBuffer(frag_, fb);
  if (frag.ops.stencil.enabled) buildStencilUpdate(frag.ops.stencil, fctx_.stencilUpdate);
  fctx_.polygonStipple = prim.polygonStipplePattern;
  fctx_.written = 0;
  fctx_.texture = &frag_.texture;
  polygonChain_ = buildFragmentChain(
      frag, fb, {.polygonStipple = prim.polygonStipple, .coverage = prim.polygonSmooth});
  lineChain_ = buildFragmentChain(frag, fb, {.polygonStipple = false, .coverage = prim.lineSmooth});
  pointChain_ =
      buildFragmentChain(frag, fb, {.polygonStipple = false, .coverage = prim.pointSmooth});
  otherChain_ = buildFragmentChain(
      frag, fb, {.polygonStipple = false, .coverage = false, .fogFromCoordinate = true});
  needZ_ = chainNeedsDepth(frag, fb);
  depthMax_ = fb.depth.maxValue();
  varyings_ = std::clamp(prim.varyingCount, 4, static_cast<int>(kVaryingCount));
  texLive_ = frag.texture.liveUnits != 0;
}

void Rasterizer::resetLineStipple() {
  stippleCounter_ = 0;
}

void Rasterizer::runSpan(const FragmentChain& chain) {
  chain.run(fctx_, span_);
  fragmentsWritten_ += fctx_.written;
  fctx_.written = 0;
}

}  // namespace softgl::raster
