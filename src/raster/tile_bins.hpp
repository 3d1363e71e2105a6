#pragma once
// Primitives binned into screen tiles, waiting for Rasterizer::flush(). Each
// tile lists the primitives that may touch it in the order they were drawn;
// tiles are rasterized independently (by several threads), so every pixel
// still sees its fragments in primitive order. A binned primitive names the
// copy of the raster state it was drawn with. All storage is fixed once
// allocated: a full store makes the rasterizer flush, never grow.
#include <cstdint>
#include <memory>
#include <vector>

#include "raster/raster_state.hpp"
#include "raster/triangle_planes.hpp"
#include "raster/triangle_setup.hpp"

namespace softgl::raster {

constexpr int kTileShift = 6;
constexpr int kTileSize = 1 << kTileShift;  // 64 x 64 pixels

// A triangle after setup, as every tile it touches rasterizes it.
struct BinnedTriangle {
  TriangleCoverage cov;
  TrianglePlanes planes;
  float depthOffset;
  uint16_t state;  // index into TileBins::states
};

struct TileBins {
  static constexpr int kMaxTriangles = 4096;
  static constexpr int kMaxStates = 32;
  static constexpr uint32_t kChunks = 16384;  // 4 MB of tile references
  static constexpr uint32_t kNone = 0xFFFFFFFFu;

  // A tile's list is a chain of chunks from one fixed pool.
  struct Chunk {
    static constexpr int kItems = 62;
    uint32_t next, count;
    uint32_t items[kItems];
  };

  TileBins();
  // Sizes the grid for a framebuffer of width x height; the bins must be empty.
  void resize(int width, int height);
  bool empty() const { return triangleCount == 0; }
  void clear();
  // Chunks free: appending to `tiles` tiles needs at most that many.
  uint32_t chunksFree() const { return kChunks - chunksUsed; }
  void append(int tile, uint32_t item) {
    uint32_t& tail = tails[static_cast<std::size_t>(tile)];
    if (tail == kNone || chunks[tail].count == Chunk::kItems) {
      const uint32_t c = chunksUsed++;
      chunks[c].next = kNone;
      chunks[c].count = 0;
      if (tail == kNone)
        heads[static_cast<std::size_t>(tile)] = c;
      else
        chunks[tail].next = c;
      tail = c;
    }
    Chunk& ch = chunks[tail];
    ch.items[ch.count++] = item;
  }

  int width = 0, height = 0, tilesX = 0, tilesY = 0;
  std::vector<uint32_t> heads, tails;  // tile ty * tilesX + tx: its first, last chunk
  std::unique_ptr<Chunk[]> chunks;
  uint32_t chunksUsed = 0;
  std::unique_ptr<BinnedTriangle[]> triangles;
  int triangleCount = 0;
  std::unique_ptr<RasterState[]> states;
  int stateCount = 0;
};

// One thread's scratch while it rasterizes tiles: its own span and a copy of
// the FragmentContext of the state it last used.
struct TileWorker {
  Span span;
  FragmentContext fctx;
  const RasterState* bound = nullptr;
  uint64_t written = 0;  // fragments counted under earlier states
  void bind(const RasterState& st) {
    if (bound == &st) return;
    written += fctx.written;
    fctx = st.fctx;
    fctx.written = 0;
    bound = &st;
  }
};

// Rasterizes tile `tile`'s primitives, in order, with w's span and context.
void rasterizeTile(const TileBins& bins, int tile, TileWorker& w);

}  // namespace softgl::raster
