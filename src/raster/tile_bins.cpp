// Tile bin storage: allocated on first use, emptied at each flush.
#include "raster/tile_bins.hpp"

#include <algorithm>

#include "raster/triangle_raster.hpp"

namespace softgl::raster {

TileBins::TileBins()
    : chunks(new Chunk[kChunks]),
      triangles(new BinnedTriangle[kMaxTriangles]),
      states(new RasterState[kMaxStates]) {}

void TileBins::resize(int w, int h) {
  width = std::max(w, 0);
  height = std::max(h, 0);
  tilesX = (width + kTileSize - 1) >> kTileShift;
  tilesY = (height + kTileSize - 1) >> kTileShift;
  const std::size_t n = static_cast<std::size_t>(tilesX) * static_cast<std::size_t>(tilesY);
  heads.assign(n, kNone);
  tails.assign(n, kNone);
}

void TileBins::clear() {
  std::fill(heads.begin(), heads.end(), kNone);
  std::fill(tails.begin(), tails.end(), kNone);
  chunksUsed = 0;
  triangleCount = 0;
  stateCount = 0;
}

void rasterizeTile(const TileBins& bins, int tile, TileWorker& w) {
  uint32_t c = bins.heads[static_cast<std::size_t>(tile)];
  if (c == TileBins::kNone) return;
  const int tx = tile % bins.tilesX, ty = tile / bins.tilesX;
  const PixelBox box{tx << kTileShift, ty << kTileShift,
                     std::min((tx + 1) << kTileShift, bins.width) - 1,
                     std::min((ty + 1) << kTileShift, bins.height) - 1};
  for (; c != TileBins::kNone; c = bins.chunks[c].next) {
    const TileBins::Chunk& ch = bins.chunks[c];
    for (uint32_t i = 0; i < ch.count; ++i) {
      const BinnedTriangle& t = bins.triangles[ch.items[i]];
      const RasterState& st = bins.states[t.state];
      w.bind(st);
      if (st.texLive) setTriangleDerivatives(t.planes, w.span);
      rasterTriangleArea(st, t.cov, t.planes, t.depthOffset, box, w.span, w.fctx);
    }
  }
}

}  // namespace softgl::raster
