#pragma once
// Everything the raster stages read for a run of primitives, as
// Rasterizer::begin() derived it from the plans: the plans themselves, the
// stage chains, the FragmentContext they start from and the clip rectangle.
// Binned primitives keep a copy per state change (TileBins), so the stages
// never read state that may have changed since the primitive was drawn.
#include "raster/framebuffer.hpp"
#include "raster/plan.hpp"
#include "raster/span.hpp"

namespace softgl::raster {

struct RasterStateFields {
  PrimitivePlan prim;
  FragmentPlan frag;
  Framebuffer* fb = nullptr;
  // ops and texture point into this object's frag.
  FragmentContext fctx;
  // polygonChain: triangles; lineChain, pointChain: no polygon stipple;
  // otherChain: pixel rectangles (no stipple, no coverage).
  FragmentChain polygonChain, lineChain, pointChain, otherChain;
  RectI clip;             // framebuffer ∩ scissor box; primitives emit only inside it
  bool needZ = false;     // a depth stage reads Span::z
  int varyings = 4;       // varying slots filled per fragment (at least the colour)
  bool texLive = false;   // a texture unit samples: fill Span::texDeriv per primitive
  uint32_t depthMax = 0;  // largest depth buffer value
};

struct RasterState : RasterStateFields {
  RasterState() { repoint(); }
  RasterState(const RasterState& o) : RasterStateFields(o) { repoint(); }
  RasterState& operator=(const RasterState& o) {
    RasterStateFields::operator=(o);
    repoint();
    return *this;
  }
  ~RasterState() = default;

 private:
  void repoint() {
    fctx.ops = &frag.ops;
    fctx.texture = &frag.texture;
  }
};

}  // namespace softgl::raster
