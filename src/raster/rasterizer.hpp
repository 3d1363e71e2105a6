#pragma once
// Primitive rasterization and the per-fragment stages.
//
// Rules (DESIGN.md): pixel centres at half-integers; triangle edges evaluated
// in fixed point with 8 subpixel bits, a top-left tie rule so that a pixel on
// an edge shared by two triangles is hit exactly once; no pixel outside the
// triangle's bounding box (intersected with the framebuffer and the scissor).
#include "raster/framebuffer.hpp"
#include "raster/plan.hpp"
#include "raster/span.hpp"
#include "raster/vertex.hpp"

namespace softgl::raster {

struct PixelRectDraw;   // raster/pixel_rect.hpp
class PixelRectSource;  // raster/pixel_rect.hpp

// f(x, y) = f0 + dx * (x - x0) + dy * (y - y0), in double for the setup.
struct TrianglePlane {
  double f0 = 0, dx = 0, dy = 0;
  double at(double ox, double oy) const { return f0 + dx * ox + dy * oy; }
};

class Rasterizer {
 public:
  // Must be called before drawing whenever the plan or the framebuffer changed.
  void begin(const PrimitivePlan& prim, const FragmentPlan& frag, Framebuffer& fb);

  // Filled triangle in window coordinates, any winding. depthOffset (from
  // glPolygonOffset, computed by the pipeline) is added to each fragment's z
  // before the depth test; the result is clamped to [0,1].
  void triangle(const Vertex& a, const Vertex& b, const Vertex& c, float depthOffset);
  // A line segment; the stipple counter continues from the previous segment
  // until resetLineStipple() (called at each glBegin and per polygon edge).
  void line(const Vertex& a, const Vertex& b, float depthOffset);
  void resetLineStipple();
  void point(const Vertex& p, float depthOffset);
  // A zoomed rectangle of pixel groups (glDrawPixels, glCopyPixels,
  // glBitmap) as fragments through the chain, or as stencil writes
  // (raster/pixel_rect.cpp).
  void pixelRect(const PixelRectDraw& d, PixelRectSource& src);

  // Number of fragments that reached the framebuffer write (for tests and,
  // later, occlusion queries).
  uint64_t fragmentsWritten() const { return fragmentsWritten_; }

 private:
  PrimitivePlan prim_;
  FragmentPlan frag_;
  Framebuffer* fb_ = nullptr;
  int stippleCounter_ = 0;
  uint64_t fragmentsWritten_ = 0;
  friend struct RasterAccess;  // lets the .cpp split helpers across files

  // Chosen in begin(): the stage chains for polygons and for lines/points
  // (no polygon stipple), what they read, and where fragments may land.
  FragmentContext fctx_;
  // otherChain_: pixel rectangles (no stipple, no coverage).
  FragmentChain polygonChain_, lineChain_, pointChain_, otherChain_;
  RectI clip_;             // framebuffer ∩ scissor box; primitives emit only inside it
  bool needZ_ = false;     // a depth stage reads Span::z
  int varyings_ = 4;       // varying slots filled per fragment (at least the colour)
  bool texLive_ = false;   // a texture unit samples: fill Span::texDeriv per primitive
  uint32_t depthMax_ = 0;  // largest depth buffer value
  Span span_;              // reused for every span: nothing is allocated per draw
  void runSpan(const FragmentChain& chain);
  void smoothPoint(const Vertex& p, float size, float depthOffset);
  void smoothLine(const Vertex& a, const Vertex& b, float depthOffset);
  void smoothTriangle(const Vertex& a, const Vertex& b, const Vertex& c, float depthOffset);
  void setTriangleDerivatives(const TrianglePlane* vp, const TrianglePlane& qp, bool persp, int nv);
};

// Whole-buffer operations.
struct ClearRequest {
  bool color = false, depth = false, stencil = false, accum = false;
  uint8_t drawBuffers = kDrawFront;  // the colour buffers cleared (DrawBuffers bits)
  std::array<float, 4> colorValue{};
  double depthValue = 1.0;
  uint32_t stencilValue = 0;
  uint32_t stencilWriteMask = 0xFFFFFFFFu;
  std::array<float, 4> accumValue{};
  std::array<bool, 4> colorMask{true, true, true, true};
  bool depthWrite = true;
  bool scissorTest = false;
  RectI scissor;
};
void clear(Framebuffer& fb, const ClearRequest& req);

}  // namespace softgl::raster
