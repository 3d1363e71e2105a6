#pragma once
// Primitive rasterization and the per-fragment stages.
//
// Rules (DESIGN.md): pixel centres at half-integers; triangle edges evaluated
// in fixed point with 8 subpixel bits; a pixel centre exactly on an edge
// belongs to the triangle whose left or bottom edge it is, so that a pixel on
// an edge shared by two triangles is hit exactly once; no pixel outside the
// triangle's bounding box (intersected with the framebuffer and the scissor).
//
// With more than one thread (setThreads) triangles are set up at once and
// binned into 64x64 tiles; flush() rasterizes the tiles on the worker pool,
// each tile's primitives in the order they were drawn. Whoever reads or
// changes the framebuffer, or anything a binned primitive refers to (texture
// images), must flush first. Lines, points, smooth polygons and pixel
// rectangles flush and run at once.
#include <array>
#include <memory>

#include "raster/framebuffer.hpp"
#include "raster/plan.hpp"
#include "raster/raster_state.hpp"
#include "raster/span.hpp"
#include "raster/vertex.hpp"

namespace softgl::raster {

struct PixelRectDraw;   // raster/pixel_rect.hpp
class PixelRectSource;  // raster/pixel_rect.hpp
struct TileBins;        // raster/tile_bins.hpp
struct TileWorker;      // raster/tile_bins.hpp
struct TriangleCoverage;
struct TrianglePlanes;

// f(x, y) = f0 + dx * (x - x0) + dy * (y - y0), in double for the setup.
struct TrianglePlane {
  double f0 = 0, dx = 0, dy = 0;
  double at(double ox, double oy) const { return f0 + dx * ox + dy * oy; }
};

class Rasterizer {
 public:
  Rasterizer();
  ~Rasterizer();
  Rasterizer(const Rasterizer&) = delete;
  Rasterizer& operator=(const Rasterizer&) = delete;

  // Threads that rasterize (1: every primitive at once on the calling thread,
  // the default). Flushes first.
  void setThreads(int threads);
  int threads() const { return threads_; }

  // Must be called before drawing whenever the plan or the framebuffer changed.
  // Binned primitives keep the state they were drawn with; a framebuffer of a
  // different size (or another one) flushes them first.
  void begin(const PrimitivePlan& prim, const FragmentPlan& frag, Framebuffer& fb);

  // Rasterizes every binned primitive; afterwards the framebuffer holds
  // everything drawn so far.
  void flush();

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

  // Number of fragments that reached the framebuffer write (occlusion
  // queries); flushes first.
  uint64_t fragmentsWritten();

 private:
  RasterState st_;  // the current state, chosen in begin()
  int stippleCounter_ = 0;
  uint64_t fragmentsWritten_ = 0;
  friend struct RasterAccess;  // lets the .cpp split helpers across files

  Span span_;  // reused for every span: nothing is allocated per draw
  void runSpan(const FragmentChain& chain);
  void smoothPoint(const Vertex& p, float size, float depthOffset);
  void smoothLine(const Vertex& a, const Vertex& b, float depthOffset);
  void smoothTriangle(const Vertex& a, const Vertex& b, const Vertex& c, float depthOffset);

  int threads_ = 1;
  std::unique_ptr<TileBins> bins_;  // allocated when threads_ > 1 and a triangle is binned
  std::unique_ptr<TileWorker[]> workers_;
  int stateSlot_ = -1;  // st_'s copy in bins_, -1 until a primitive needs one
  // Bins a triangle with its planes; false if it must be drawn at once (it
  // touches more tiles than the bins hold).
  bool binTriangle(const TriangleCoverage& cov, const Vertex& v0, const Vertex& v1,
                   const Vertex& v2, const std::array<double, 3>& x, const std::array<double, 3>& y,
                   const Vertex& flatFrom, float depthOffset);
  void flushIfBinned() {
    if (bins_ != nullptr) flush();
  }
  // The triangle planes of the direct path, kept to avoid re-initializing them.
  std::unique_ptr<TrianglePlanes> planes_;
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
