// Filled triangles: fixed-point coverage (triangle_setup), attribute planes,
// spans of at most Span::kMax fragments through the polygon stage chain, at
// once or binned into tiles (tile_bins).
#include <algorithm>
#include <cmath>
#include <cstring>

#include "raster/framebuffer_access.hpp"
#include "raster/guard_band_clip.hpp"
#include "raster/rasterizer.hpp"
#include "raster/tile_bins.hpp"
#include "raster/triangle_planes.hpp"
#include "raster/triangle_raster.hpp"
#include "raster/triangle_setup.hpp"

namespace softgl::raster {
namespace {

using Plane = TrianglePlane;

struct PlaneSolver {
  double e1x, e1y, e2x, e2y, invDet;
  Plane solve(double f0, double f1, double f2) const {
    const double d1 = f1 - f0, d2 = f2 - f0;
    return {f0, (d1 * e2y - d2 * e1y) * invDet, (d2 * e1x - d1 * e2x) * invDet};
  }
};

bool insideGuardBand(const Vertex& v) {
  return std::fabs(double{v.x}) <= kGuardBand && std::fabs(double{v.y}) <= kGuardBand;
}

// Clipped pieces are cut well inside the guard band.
constexpr double kGuardClipLimit = kGuardBand / 2;

}  // namespace

void setTriangleDerivatives(const TrianglePlanes& p, Span& s) {
  TexDerivatives& d = s.texDeriv;
  d.perspective = p.perspective;
  d.qdx = p.perspective ? static_cast<float>(p.q.dx) : 0.0f;
  d.qdy = p.perspective ? static_cast<float>(p.q.dy) : 0.0f;
  for (int k = kTexCoord0; k < p.varyings; ++k) {
    d.dx[static_cast<std::size_t>(k - kTexCoord0)] =
        static_cast<float>(p.v[static_cast<std::size_t>(k)].dx);
    d.dy[static_cast<std::size_t>(k - kTexCoord0)] =
        static_cast<float>(p.v[static_cast<std::size_t>(k)].dy);
  }
}

void rasterTriangleArea(const RasterState& st, const TriangleCoverage& cov, const TrianglePlanes& p,
                        float depthOffset, const PixelBox& area, Span& s, FragmentContext& fctx) {
  const int y0 = std::max(cov.yMin, area.y0), y1 = std::min(cov.yMax, area.y1);
  if (y0 > y1) return;
  TriangleCoverage::RowWalk walk(cov, y0);
  for (int row = y0; row <= y1; ++row, walk.next()) {
    int xl = 0, xr = 0;
    if (!walk.row(xl, xr)) continue;
    const int lo = std::max(xl, area.x0), hi = std::min(xr, area.x1);
    if (lo > hi) continue;
    // The serial spans of the row start at xl + k * Span::kMax.
    for (int xs = lo - (lo - xl) % Span::kMax; xs <= hi; xs += Span::kMax) {
      const int a = std::max(xs, lo), b = std::min(xs + Span::kMax - 1, hi);
      s.x = a;
      s.y = row;
      s.count = b - a + 1;
      std::memset(s.live, 1, static_cast<std::size_t>(s.count));
      fillTriangleSpan(p, s, st.needZ, st.depthMax, double{depthOffset}, false, a - xs);
      st.polygonChain.run(fctx, s);
    }
  }
}

void Rasterizer::triangle(const Vertex& a, const Vertex& b, const Vertex& c, float depthOffset) {
  if (st_.fb == nullptr || st_.clip.w <= 0 || st_.clip.h <= 0) return;
  if (!finiteVertex(a) || !finiteVertex(b) || !finiteVertex(c) || !std::isfinite(depthOffset))
    return;
  if (!insideGuardBand(a) || !insideGuardBand(b) || !insideGuardBand(c)) {
    Vertex poly[kGuardClipMaxVertices];
    const int n =
        clipToGuardBand(a, b, c, kGuardClipLimit, st_.prim.perspective, st_.varyings, poly);
    Vertex& first = poly[0];
    if (st_.prim.flatShade) std::copy_n(a.v.begin(), kFog, first.v.begin());  // a's colours
    for (int i = 1; i + 1 < n; ++i) triangle(first, poly[i], poly[i + 1], depthOffset);
    return;
  }
  if (st_.prim.polygonSmooth) {
    flushIfBinned();
    return smoothTriangle(a, b, c, depthOffset);
  }
  TriangleCoverage cov;
  if (!cov.setup(a, b, c, st_.clip)) return;
  const Vertex& v0 = a;
  const Vertex& v1 = cov.swapped ? c : b;
  const Vertex& v2 = cov.swapped ? b : c;

  constexpr double kUnit = 1.0 / kSubpixelOne;
  const std::array<double, 3> x = {static_cast<double>(cov.X[0]) * kUnit,
                                   static_cast<double>(cov.X[1]) * kUnit,
                                   static_cast<double>(cov.X[2]) * kUnit};
  const std::array<double, 3> y = {static_cast<double>(cov.Y[0]) * kUnit,
                                   static_cast<double>(cov.Y[1]) * kUnit,
                                   static_cast<double>(cov.Y[2]) * kUnit};
  if (threads_ > 1) {
    if (binTriangle(cov, v0, v1, v2, x, y, a, depthOffset)) return;
  }
  if (!planes_) planes_ = std::make_unique<TrianglePlanes>();
  TrianglePlanes& p = *planes_;
  setupTrianglePlanes(v0, v1, v2, x, y, a, st_.varyings, st_.prim.flatShade, st_.prim.perspective,
                      p);
  if (st_.texLive) setTriangleDerivatives(p, span_);
  const RectI& k = st_.clip;
  rasterTriangleArea(st_, cov, p, depthOffset, {k.x, k.y, k.x + k.w - 1, k.y + k.h - 1}, span_,
                     st_.fctx);
  fragmentsWritten_ += st_.fctx.written;
  st_.fctx.written = 0;
}

bool Rasterizer::binTriangle(const TriangleCoverage& cov, const Vertex& v0, const Vertex& v1,
                             const Vertex& v2, const std::array<double, 3>& x,
                             const std::array<double, 3>& y, const Vertex& flatFrom,
                             float depthOffset) {
  if (!bins_) {
    bins_ = std::make_unique<TileBins>();
    bins_->resize(st_.fb->width(), st_.fb->height());
  }
  TileBins& b = *bins_;
  const int tx0 = cov.xMin >> kTileShift, tx1 = cov.xMax >> kTileShift;
  const int ty0 = cov.yMin >> kTileShift, ty1 = cov.yMax >> kTileShift;
  const auto tiles = static_cast<uint32_t>((tx1 - tx0 + 1) * (ty1 - ty0 + 1));
  if (tiles > TileBins::kChunks) return false;
  if (b.triangleCount == TileBins::kMaxTriangles || b.chunksFree() < tiles ||
      (stateSlot_ < 0 && b.stateCount == TileBins::kMaxStates))
    flush();
  if (stateSlot_ < 0) {
    stateSlot_ = b.stateCount++;
    b.states[stateSlot_] = st_;
  }
  const auto index = static_cast<uint32_t>(b.triangleCount++);
  BinnedTriangle& t = b.triangles[index];
  t.cov = cov;
  setupTrianglePlanes(v0, v1, v2, x, y, flatFrom, st_.varyings, st_.prim.flatShade,
                      st_.prim.perspective, t.planes);
  t.depthOffset = depthOffset;
  t.state = static_cast<uint16_t>(stateSlot_);
  for (int ty = ty0; ty <= ty1; ++ty) {
    for (int tx = tx0; tx <= tx1; ++tx) {
      if (tiles > 1) {
        // Large triangles skip the tiles of their bounding box they miss.
        const int x0 = std::max(tx << kTileShift, cov.xMin),
                  y0 = std::max(ty << kTileShift, cov.yMin);
        const int x1 = std::min(((tx + 1) << kTileShift) - 1, cov.xMax);
        const int y1 = std::min(((ty + 1) << kTileShift) - 1, cov.yMax);
        if (cov.missesRect(x0, y0, x1, y1)) continue;
      }
      b.append(ty * b.tilesX + tx, index);
    }
  }
  return true;
}

void setupTrianglePlanes(const Vertex& v0, const Vertex& v1, const Vertex& v2,
                         const std::array<double, 3>& x, const std::array<double, 3>& y,
                         const Vertex& flatFrom, int varyings, bool flatShade, bool perspective,
                         TrianglePlanes& p) {
  PlaneSolver ps{};
  ps.e1x = x[1] - x[0];
  ps.e1y = y[1] - y[0];
  ps.e2x = x[2] - x[0];
  ps.e2y = y[2] - y[0];
  ps.invDet = 1.0 / (ps.e1x * ps.e2y - ps.e2x * ps.e1y);
  p.x0 = x[0];
  p.y0 = y[0];
  // z is linear in window space (GL 1.5 §3.5.1), the offset added per fragment.
  p.z = ps.solve(v0.z, v1.z, v2.z);
  p.varyings = varyings;
  // Flat shading holds the colours (GL 1.5 §2.14.7); fog and texture
  // coordinates are still interpolated.
  p.flat = flatShade ? std::min(varyings, static_cast<int>(kFog)) : 0;
  for (int k = 0; k < p.flat; ++k) p.flatValues[static_cast<std::size_t>(k)] = flatFrom.v[k];
  p.perspective = perspective;
  p.qMin = std::min({v0.invW, v1.invW, v2.invW});
  p.qMax = std::max({v0.invW, v1.invW, v2.invW});
  if (perspective) {
    p.q = ps.solve(v0.invW, v1.invW, v2.invW);
    for (int k = p.flat; k < varyings; ++k)
      p.v[static_cast<std::size_t>(k)] =
          ps.solve(double{v0.v[k]} * double{v0.invW}, double{v1.v[k]} * double{v1.invW},
                   double{v2.v[k]} * double{v2.invW});
  } else {
    for (int k = p.flat; k < varyings; ++k)
      p.v[static_cast<std::size_t>(k)] = ps.solve(v0.v[k], v1.v[k], v2.v[k]);
  }
}

void fillTriangleSpan(const TrianglePlanes& p, Span& s, bool needZ, uint32_t depthMax,
                      double depthOffset, bool clampQ, int first) {
  const int n = s.count;
  const double ox = s.x - first + 0.5 - p.x0, oy = s.y + 0.5 - p.y0;
  if (needZ) {
    const double zs = p.z.at(ox, oy) + depthOffset;
    for (int i = 0; i < n; ++i) s.z[i] = quantizeDepth(zs + (i + first) * p.z.dx, depthMax);
  }
  for (int k = 0; k < p.flat; ++k)
    std::fill_n(s.var[k], n, p.flatValues[static_cast<std::size_t>(k)]);
  if (p.flat >= p.varyings) return;
  if (p.perspective) {
    const auto qs = static_cast<float>(p.q.at(ox, oy)), dq = static_cast<float>(p.q.dx);
    if (clampQ) {
      for (int i = 0; i < n; ++i)
        s.w[i] = 1.0f / std::clamp(qs + static_cast<float>(i + first) * dq, p.qMin, p.qMax);
    } else {
      for (int i = 0; i < n; ++i) s.w[i] = 1.0f / (qs + static_cast<float>(i + first) * dq);
    }
    for (int k = p.flat; k < p.varyings; ++k) {
      const TrianglePlane& f = p.v[static_cast<std::size_t>(k)];
      const auto fs = static_cast<float>(f.at(ox, oy)), df = static_cast<float>(f.dx);
      float* out = s.var[k];
      for (int i = 0; i < n; ++i) out[i] = (fs + static_cast<float>(i + first) * df) * s.w[i];
    }
  } else {
    for (int k = p.flat; k < p.varyings; ++k) {
      const TrianglePlane& f = p.v[static_cast<std::size_t>(k)];
      const auto fs = static_cast<float>(f.at(ox, oy)), df = static_cast<float>(f.dx);
      float* out = s.var[k];
      for (int i = 0; i < n; ++i) out[i] = fs + static_cast<float>(i + first) * df;
    }
  }
}

}  // namespace softgl::raster
