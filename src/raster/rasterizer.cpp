// Plan selection for the rasterizer (clip rectangle and fragment chains) and
// the flush of binned primitives over the worker pool.
#include "raster/rasterizer.hpp"

#include <algorithm>
#include <atomic>

#include "raster/fragment_ops_stages.hpp"
#include "raster/fragment_stages.hpp"
#include "raster/tile_bins.hpp"
#include "raster/triangle_planes.hpp"
#include "raster/worker_pool.hpp"

namespace softgl::raster {

Rasterizer::Rasterizer() = default;
// Binned work that was never flushed is dropped: the framebuffer it would
// land in may be gone already (the platform flushes where it must).
Rasterizer::~Rasterizer() = default;

void Rasterizer::setThreads(int threads) {
  flushIfBinned();
  threads_ = std::clamp(threads, 1, WorkerPool::kMaxThreads);
  workers_.reset();
  if (threads_ == 1) bins_.reset();
}

void Rasterizer::begin(const PrimitivePlan& prim, const FragmentPlan& frag, Framebuffer& fb) {
  // The bins hold one framebuffer's tiles.
  if (bins_ && (st_.fb != &fb || bins_->width != fb.width() || bins_->height != fb.height())) {
    flush();
    bins_->resize(fb.width(), fb.height());
  }
  stateSlot_ = -1;
  fragmentsWritten_ += st_.fctx.written;
  RasterState& s = st_;
  s.prim = prim;
  s.frag = frag;
  s.fb = &fb;
  s.clip = {0, 0, fb.color.base ? std::max(fb.width(), 0) : 0, std::max(fb.height(), 0)};
  if (frag.scissorTest) {
    const int64_t x0 = std::max<int64_t>(s.clip.x, frag.scissor.x);
    const int64_t y0 = std::max<int64_t>(s.clip.y, frag.scissor.y);
    const int64_t x1 = std::min<int64_t>(s.clip.w, int64_t{frag.scissor.x} + frag.scissor.w);
    const int64_t y1 = std::min<int64_t>(s.clip.h, int64_t{frag.scissor.y} + frag.scissor.h);
    s.clip = {static_cast<int>(x0), static_cast<int>(y0),
              static_cast<int>(std::max<int64_t>(x1 - x0, 0)),
              static_cast<int>(std::max<int64_t>(y1 - y0, 0))};
  }
  s.fctx.fb = &fb;
  s.fctx.target = firstDrawBuffer(s.frag, fb);
  if (frag.ops.stencil.enabled) buildStencilUpdate(frag.ops.stencil, s.fctx.stencilUpdate);
  s.fctx.polygonStipple = prim.polygonStipplePattern;
  s.fctx.written = 0;
  s.polygonChain = buildFragmentChain(
      frag, fb, {.polygonStipple = prim.polygonStipple, .coverage = prim.polygonSmooth});
  s.lineChain =
      buildFragmentChain(frag, fb, {.polygonStipple = false, .coverage = prim.lineSmooth});
  s.pointChain =
      buildFragmentChain(frag, fb, {.polygonStipple = false, .coverage = prim.pointSmooth});
  s.otherChain = buildFragmentChain(
      frag, fb, {.polygonStipple = false, .coverage = false, .fogFromCoordinate = true});
  s.needZ = chainNeedsDepth(frag, fb);
  s.depthMax = fb.depth.maxValue();
  s.varyings = std::clamp(prim.varyingCount, 4, static_cast<int>(kVaryingCount));
  s.texLive = frag.texture.liveUnits != 0;
}

void Rasterizer::resetLineStipple() {
  stippleCounter_ = 0;
}

void Rasterizer::runSpan(const FragmentChain& chain) {
  chain.run(st_.fctx, span_);
  fragmentsWritten_ += st_.fctx.written;
  st_.fctx.written = 0;
}

uint64_t Rasterizer::fragmentsWritten() {
  flushIfBinned();
  return fragmentsWritten_ + st_.fctx.written;
}

namespace {

struct FlushJob {
  const TileBins* bins;
  TileWorker* workers;
  int tiles;
  std::atomic<int> next{0};
};

// Each worker takes the next tile not yet taken until none is left.
void rasterizeTiles(void* data, int worker) {
  auto& job = *static_cast<FlushJob*>(data);
  TileWorker& w = job.workers[worker];
  for (;;) {
    const int tile = job.next.fetch_add(1, std::memory_order_relaxed);
    if (tile >= job.tiles) break;
    rasterizeTile(*job.bins, tile, w);
  }
}

}  // namespace

void Rasterizer::flush() {
  if (!bins_ || bins_->empty()) return;
  TileBins& b = *bins_;
  if (!workers_) workers_ = std::make_unique<TileWorker[]>(static_cast<std::size_t>(threads_));
  FlushJob job;
  job.bins = &b;
  job.workers = workers_.get();
  job.tiles = b.tilesX * b.tilesY;
  WorkerPool* pool = WorkerPool::shared();
  const int workers = std::min(threads_, job.tiles);
  const int ran = pool ? pool->run(workers, &rasterizeTiles, &job) : (rasterizeTiles(&job, 0), 1);
  for (int i = 0; i < ran; ++i) {
    TileWorker& w = workers_[static_cast<std::size_t>(i)];
    fragmentsWritten_ += w.written + w.fctx.written;
    w.written = 0;
    w.fctx.written = 0;
    w.bound = nullptr;
  }
  b.clear();
  stateSlot_ = -1;
}

}  // namespace softgl::raster
