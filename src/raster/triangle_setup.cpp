// Fixed-point triangle edge setup and exact per-row coverage.
#include "raster/triangle_setup.hpp"

#include <algorithm>
#include <cmath>

namespace softgl::raster {
namespace {

constexpr int64_t kOne = kSubpixelOne, kHalf = kSubpixelHalf;

int64_t floorDiv(int64_t n, int64_t d) {
  int64_t q = n / d;
  if ((n % d != 0) && ((n < 0) != (d < 0))) --q;
  return q;
}
int64_t ceilDiv(int64_t n, int64_t d) {
  int64_t q = n / d;
  if ((n % d != 0) && ((n < 0) == (d < 0))) ++q;
  return q;
}

bool snap(float v, int64_t& out) {
  if (!std::isfinite(v) || std::fabs(double{v}) > kGuardBand) return false;
  out = static_cast<int64_t>(roundToIntegral(static_cast<double>(v) * double{kSubpixelOne}));
  return true;
}

// Pixel index range whose centres (i * kOne + kHalf) lie in [lo, hi] (fixed units).
int firstCentreAtOrAbove(int64_t lo) {
  return static_cast<int>(ceilDiv(lo - kHalf, kOne));
}
int lastCentreAtOrBelow(int64_t hi) {
  return static_cast<int>(floorDiv(hi - kHalf, kOne));
}

}  // namespace

bool edgeOwnsTies(int64_t dx, int64_t dy) {
  // Counter-clockwise in y-up window space: left edges run downwards, bottom
  // edges towards +x. Those own the centres on them; right and top edges
  // do not, so two triangles sharing an edge never both take a centre.
  return dy < 0 || (dy == 0 && dx > 0);
}

bool TriangleCoverage::setup(const Vertex& a, const Vertex& b, const Vertex& c, const RectI& clip) {
  yMin = 0;
  yMax = -1;
  if (!snap(a.x, X[0]) || !snap(a.y, Y[0]) || !snap(b.x, X[1]) || !snap(b.y, Y[1]) ||
      !snap(c.x, X[2]) || !snap(c.y, Y[2]))
    return false;
  const int64_t area = (X[1] - X[0]) * (Y[2] - Y[0]) - (Y[1] - Y[0]) * (X[2] - X[0]);
  if (area == 0) return false;
  swapped = area < 0;
  if (swapped) {
    std::swap(X[1], X[2]);
    std::swap(Y[1], Y[2]);
  }
  const int64_t x0 = std::min({X[0], X[1], X[2]}), x1 = std::max({X[0], X[1], X[2]});
  const int64_t y0 = std::min({Y[0], Y[1], Y[2]}), y1 = std::max({Y[0], Y[1], Y[2]});
  xMin = std::max(firstCentreAtOrAbove(x0), clip.x);
  xMax = std::min(lastCentreAtOrBelow(x1), clip.x + clip.w - 1);
  yMin = std::max(firstCentreAtOrAbove(y0), clip.y);
  yMax = std::min(lastCentreAtOrBelow(y1), clip.y + clip.h - 1);
  if (xMin > xMax || yMin > yMax) return false;
  for (int i = 0; i < 3; ++i) {
    const int j = i == 2 ? 0 : i + 1;
    const int64_t dx = X[j] - X[i], dy = Y[j] - Y[i];
    Edge& e = edges[i];
    e.a = -dy;
    e.b = dx;
    // Relative to vertex 0 so that every product stays below 2^61.
    e.c = -(e.a * (X[i] - X[0]) + e.b * (Y[i] - Y[0])) - (edgeOwnsTies(dx, dy) ? 0 : 1);
  }
  return true;
}

bool TriangleCoverage::row(int y, int& x0, int& x1) const {
  // Rows are inside the bounding box, so |py - Y0| < 2^30.
  const int64_t py = int64_t{y} * kOne + kHalf - Y[0];
  int64_t lo = xMin, hi = xMax;
  for (const Edge& e : edges) {
    // Inside iff a*(kOne*x + kHalf - X0) + cr >= 0.
    const int64_t cr = e.b * py + e.c;
    if (e.a == 0) {
      if (cr < 0) return false;
      continue;
    }
    const int64_t n = -cr - e.a * (kHalf - X[0]), d = kOne * e.a;
    if (e.a > 0)
      lo = std::max(lo, ceilDiv(n, d));
    else
      hi = std::min(hi, floorDiv(n, d));
  }
  if (lo > hi) return false;
  x0 = static_cast<int>(lo);
  x1 = static_cast<int>(hi);
  return true;
}

int64_t TriangleCoverage::edgeAt(const Edge& e, int x, int y) const {
  return e.a * (int64_t{x} * kOne + kHalf - X[0]) + e.b * (int64_t{y} * kOne + kHalf - Y[0]) + e.c;
}

bool TriangleCoverage::coversRect(int x0, int y0, int x1, int y1) const {
  // An edge function is linear: its minimum over the rectangle is at a corner.
  for (const Edge& e : edges) {
    const int cx = e.a >= 0 ? x0 : x1, cy = e.b >= 0 ? y0 : y1;
    if (edgeAt(e, cx, cy) < 0) return false;
  }
  return true;
}

bool TriangleCoverage::missesRect(int x0, int y0, int x1, int y1) const {
  for (const Edge& e : edges) {
    const int cx = e.a >= 0 ? x1 : x0, cy = e.b >= 0 ? y1 : y0;
    if (edgeAt(e, cx, cy) < 0) return true;
  }
  return false;
}

TriangleCoverage::RowWalk::RowWalk(const TriangleCoverage& cov, int y0)
    : xMin_(cov.xMin), xMax_(cov.xMax) {
  const int64_t py = int64_t{y0} * kOne + kHalf - cov.Y[0];
  for (const Edge& e : cov.edges) {
    // As row(): x >= n / d (a > 0) or x <= n / d (a < 0), n falling by
    // kOne * b a row. The upper bounds divide -n by -d so that d > 0.
    const int64_t cr = e.b * py + e.c;
    if (e.a == 0) {
      flat_[nFlat_++] = {cr, 0, 0, kOne * e.b, 0};
      continue;
    }
    const bool lower = e.a > 0;
    const int64_t n = -cr - e.a * (kHalf - cov.X[0]);
    const int64_t m = lower ? n : -n, d = kOne * (lower ? e.a : -e.a);
    const int64_t step = kOne * (lower ? -e.b : e.b);
    Bound bd{};
    bd.d = d;
    bd.q = floorDiv(m, d);
    bd.r = m - bd.q * d;
    bd.qStep = floorDiv(step, d);
    bd.rStep = step - bd.qStep * d;
    if (lower)
      lo_[nLo_++] = bd;
    else
      hi_[nHi_++] = bd;
  }
}

bool TriangleCoverage::RowWalk::row(int& x0, int& x1) const {
  for (int i = 0; i < nFlat_; ++i)
    if (flat_[i].q < 0) return false;
  int64_t lo = xMin_, hi = xMax_;
  for (int i = 0; i < nLo_; ++i) lo = std::max(lo, lo_[i].q + (lo_[i].r != 0 ? 1 : 0));
  for (int i = 0; i < nHi_; ++i) hi = std::min(hi, hi_[i].q);
  if (lo > hi) return false;
  x0 = static_cast<int>(lo);
  x1 = static_cast<int>(hi);
  return true;
}

void TriangleCoverage::RowWalk::next() {
  for (int i = 0; i < nFlat_; ++i) flat_[i].q += flat_[i].qStep;
  auto step = [](Bound& b) {
    b.q += b.qStep;
    b.r += b.rStep;
    if (b.r >= b.d) {
      b.r -= b.d;
      ++b.q;
    }
  };
  for (int i = 0; i < nLo_; ++i) step(lo_[i]);
  for (int i = 0; i < nHi_; ++i) step(hi_[i]);
}

}  // namespace softgl::raster
