// Fixed-point triangle edge setup and exact per-row coverage.
#include "raster/triangle_setup.hpp"

#include <algorithm>
#include <cmath>

namespace softgl::raster {
namespace {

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
  out = static_cast<int64_t>(std::nearbyint(static_cast<double>(v) * double{kSubpixelOne}));
  return true;
}

// Pixel index range whose centres (i*256 + 128) lie in [lo, hi] (fixed units).
int firstCentreAtOrAbove(int64_t lo) {
  return static_cast<int>(ceilDiv(lo - 128, 256));
}
int lastCentreAtOrBelow(int64_t hi) {
  return static_cast<int>(floorDiv(hi - 128, 256));
}

}  // namespace

bool edgeOwnsTies(int64_t dx, int64_t dy) {
  // Counter-clockwise in y-up window space: left edges run downwards, the top
  // edge runs towards -x. "Top-left" in the image as seen with row 0 at the
  // bottom means: left edges and bottom edges (which run towards +x).
  return dy < 0 || (dy == 0 && dx > 0);
}

bool TriangleCoverage::setup(const Vertex& a, const Vertex& b, const Vertex& c, const RectI& clip) {
  yMin = 0;
  yMax = -1;
  const Vertex* v[3] = {&a, &b, &c};
  for (int i = 0; i < 3; ++i)
    if (!snap(v[i]->x, X[i]) || !snap(v[i]->y, Y[i])) return false;
  int64_t area = (X[1] - X[0]) * (Y[2] - Y[0]) - (Y[1] - Y[0]) * (X[2] - X[0]);
  if (area == 0) return false;
  swapped = area < 0;
  if (swapped) {
    std::swap(X[1], X[2]);
    std::swap(Y[1], Y[2]);
  }
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3;
    const int64_t dx = X[j] - X[i], dy = Y[j] - Y[i];
    Edge& e = edges_[i];
    e.a = -dy;
    e.b = dx;
    // Relative to vertex 0 so that every product stays below 2^61.
    e.c = -(e.a * (X[i] - X[0]) + e.b * (Y[i] - Y[0])) - (edgeOwnsTies(dx, dy) ? 0 : 1);
  }
  const int64_t x0 = std::min({X[0], X[1], X[2]}), x1 = std::max({X[0], X[1], X[2]});
  const int64_t y0 = std::min({Y[0], Y[1], Y[2]}), y1 = std::max({Y[0], Y[1], Y[2]});
  xMin = std::max(firstCentreAtOrAbove(x0), clip.x);
  xMax = std::min(lastCentreAtOrBelow(x1), clip.x + clip.w - 1);
  yMin = std::max(firstCentreAtOrAbove(y0), clip.y);
  yMax = std::min(lastCentreAtOrBelow(y1), clip.y + clip.h - 1);
  return xMin <= xMax && yMin <= yMax;
}

bool TriangleCoverage::row(int y, int& x0, int& x1) const {
  // Rows are inside the bounding box, so |py - Y0| < 2^30.
  const int64_t py = int64_t{y} * 256 + 128 - Y[0];
  int64_t lo = xMin, hi = xMax;
  for (const Edge& e : edges_) {
    // Inside iff a*(256x + 128 - X0) + cr >= 0.
    const int64_t cr = e.b * py + e.c;
    if (e.a == 0) {
      if (cr < 0) return false;
      continue;
    }
    const int64_t n = -cr - e.a * (128 - X[0]), d = 256 * e.a;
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

}  // namespace softgl::raster
