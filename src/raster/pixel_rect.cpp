// Zoomed pixel rectangles into fragments (see pixel_rect.hpp).
#include "raster/pixel_rect.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "raster/framebuffer_access.hpp"
#include "raster/rasterizer.hpp"

namespace softgl::raster {

namespace {

// One axis of the zoom: group n covers the pixels p whose centre p + 0.5 lies
// in [origin + zoom n, origin + zoom (n + 1)) (the ends swapped for a negative
// zoom), i.e. pixels edge(n) .. edge(n + 1) - 1.
struct ZoomAxis {
  double origin, zoom;
  int64_t groups;

  // First pixel whose centre is at or right of origin + zoom n.
  double edge(int64_t n) const {
    const double e = std::ceil(origin + zoom * static_cast<double>(n) - 0.5);
    return std::clamp(e, -4.0e18, 4.0e18);
  }
  // The pixel range [lo, hi) the groups cover, within [c0, c1).
  void range(int c0, int c1, int& lo, int& hi) const {
    lo = hi = c0;
    if (groups <= 0 || !(zoom != 0.0) || !std::isfinite(zoom) || !std::isfinite(origin)) return;
    const double a = zoom > 0.0 ? edge(0) : edge(groups);
    const double b = zoom > 0.0 ? edge(groups) : edge(0);
    lo = static_cast<int>(std::clamp(a, double(c0), double(c1)));
    hi = static_cast<int>(std::clamp(b, double(c0), double(c1)));
    if (hi < lo) hi = lo;
  }
  // The group of pixel p (in range()), or -1 if rounding left it between groups.
  int64_t group(int p) const {
    const double estimate = std::floor((p + 0.5 - origin) / zoom);
    int64_t n = static_cast<int64_t>(std::clamp(estimate, 0.0, double(groups - 1)));
    const double x = p;
    for (int step = 0; step < 4; ++step) {
      const double lo = zoom > 0.0 ? edge(n) : edge(n + 1);
      const double hi = zoom > 0.0 ? edge(n + 1) : edge(n);
      if (x >= lo && x < hi) return n;
      n += (x < lo) == (zoom > 0.0) ? -1 : 1;
      if (n < 0 || n >= groups) return -1;
    }
    return -1;
  }
};

// Per-draw scratch, kept between draws so that steady drawing does not allocate.
struct Scratch {
  std::vector<int64_t> column;  // group of each visible pixel column
  std::vector<int> slot;        // its place in the fetched groups
  std::vector<float> rgba;
  std::vector<double> depth;
  std::vector<uint32_t> index;
  std::vector<uint8_t> keep;
  std::vector<int64_t> fetchFirst;  // fetch runs: first group, count, slot
  std::vector<int> fetchCount, fetchSlot;
};

Scratch& scratch() {
  thread_local Scratch s;
  return s;
}

// Chooses how to fetch the columns' groups: one run if they are dense,
// else one run per distinct group (a tiny zoom over a huge row).
void planFetch(Scratch& s) {
  s.fetchFirst.clear();
  s.fetchCount.clear();
  s.fetchSlot.clear();
  s.slot.assign(s.column.size(), -1);
  int64_t lo = INT64_MAX, hi = -1, distinct = 0, last = -1;
  for (const int64_t g : s.column) {
    if (g < 0) continue;
    lo = std::min(lo, g);
    hi = std::max(hi, g);
    if (g != last) ++distinct;
    last = g;
  }
  if (hi < 0) return;
  if (hi - lo + 1 <= 2 * distinct + 64) {
    s.fetchFirst.push_back(lo);
    s.fetchCount.push_back(static_cast<int>(hi - lo + 1));
    s.fetchSlot.push_back(0);
    for (std::size_t i = 0; i < s.column.size(); ++i)
      if (s.column[i] >= 0) s.slot[i] = static_cast<int>(s.column[i] - lo);
    return;
  }
  int next = 0;
  last = -1;
  for (std::size_t i = 0; i < s.column.size(); ++i) {
    const int64_t g = s.column[i];
    if (g < 0) continue;
    if (g != last) {
      s.fetchFirst.push_back(g);
      s.fetchCount.push_back(1);
      s.fetchSlot.push_back(next++);
      last = g;
    }
    s.slot[i] = next - 1;
  }
}

int fetchedGroups(const Scratch& s) {
  int n = 0;
  for (std::size_t k = 0; k < s.fetchCount.size(); ++k)
    n = std::max(n, s.fetchSlot[k] + s.fetchCount[k]);
  return n;
}

}  // namespace

void Rasterizer::pixelRect(const PixelRectDraw& d, PixelRectSource& src) {
  if (st_.fb == nullptr || d.width <= 0 || d.height <= 0) return;
  flushIfBinned();
  const bool stencil = d.kind == PixelRectKind::Stencil;
  // Stencil writes pass the pixel ownership and scissor tests only.
  if (stencil && (st_.fb->stencil.bits == 0 ||
                  st_.fb->stencil.values.size() < static_cast<std::size_t>(st_.fb->width()) *
                                                      static_cast<std::size_t>(st_.fb->height())))
    return;
  RectI clip = st_.clip;
  if (stencil && !st_.fb->color.base) {  // the clip rectangle is empty without a colour buffer
    clip.w = st_.frag.scissorTest ? clip.w : st_.fb->width();
    clip.h = st_.frag.scissorTest ? clip.h : st_.fb->height();
  }
  const ZoomAxis ax{d.x, d.zoomX, d.width}, ay{d.y, d.zoomY, d.height};
  int x0 = 0, x1 = 0, y0 = 0, y1 = 0;
  ax.range(clip.x, clip.x + clip.w, x0, x1);
  ay.range(clip.y, clip.y + clip.h, y0, y1);
  if (x0 >= x1 || y0 >= y1) return;

  Scratch& s = scratch();
  s.column.resize(static_cast<std::size_t>(x1 - x0));
  for (int x = x0; x < x1; ++x) s.column[static_cast<std::size_t>(x - x0)] = ax.group(x);
  planFetch(s);
  const auto fetched = static_cast<std::size_t>(fetchedGroups(s));
  if (fetched == 0) return;
  s.rgba.resize(4 * fetched);
  s.depth.resize(fetched);
  s.index.resize(fetched);
  s.keep.assign(fetched, 1);

  const bool color = d.kind == PixelRectKind::Color, depth = d.kind == PixelRectKind::Depth;
  const auto fragZ = static_cast<double>(d.fragment.z);
  int64_t haveRow = -1;
  // Rows are visited bottom to top for a positive zoom and top to bottom for
  // a negative one, so that each source row is fetched once, in order.
  const bool up = d.zoomY > 0.0;
  for (int k = 0; k < y1 - y0; ++k) {
    const int y = up ? y0 + k : y1 - 1 - k;
    const int64_t row = ay.group(y);
    if (row < 0) continue;
    if (row != haveRow) {
      for (std::size_t r = 0; r < s.fetchFirst.size(); ++r) {
        const auto at = static_cast<std::size_t>(s.fetchSlot[r]);
        PixelGroups g;
        g.rgba = color ? &s.rgba[4 * at] : nullptr;
        g.depth = depth ? &s.depth[at] : nullptr;
        g.index = stencil ? &s.index[at] : nullptr;
        g.keep = d.useKeep ? &s.keep[at] : nullptr;
        src.fetch(static_cast<int>(row), s.fetchFirst[r], s.fetchCount[r], g);
      }
      haveRow = row;
    }
    if (stencil) {
      const std::size_t base =
          static_cast<std::size_t>(y) * static_cast<std::size_t>(st_.fb->width());
      const auto mask = static_cast<uint8_t>(d.stencilWriteMask);
      for (int x = x0; x < x1; ++x) {
        const int slot = s.slot[static_cast<std::size_t>(x - x0)];
        if (slot < 0 || !s.keep[static_cast<std::size_t>(slot)]) continue;
        uint8_t& v = st_.fb->stencil.values[base + static_cast<std::size_t>(x)];
        v = static_cast<uint8_t>(
            (v & ~mask) | (static_cast<uint8_t>(s.index[static_cast<std::size_t>(slot)]) & mask));
      }
      continue;
    }
    Span& sp = span_;
    for (int x = x0; x < x1; x += Span::kMax) {
      sp.x = x;
      sp.y = y;
      sp.count = std::min(Span::kMax, x1 - x);
      for (int i = 0; i < sp.count; ++i) {
        const int slot = s.slot[static_cast<std::size_t>(x - x0 + i)];
        const auto at = static_cast<std::size_t>(slot < 0 ? 0 : slot);
        sp.live[i] = slot >= 0 && s.keep[at];
        const double z = depth ? s.depth[at] : fragZ;
        if (st_.needZ) sp.z[i] = quantizeDepth(z, st_.depthMax);
        for (int v = 0; v < kVaryingCount; ++v)
          sp.var[v][i] = d.fragment.v[static_cast<std::size_t>(v)];
        if (color)
          for (int c = 0; c < 4; ++c)
            sp.var[kColorR + c][i] = s.rgba[4 * at + static_cast<std::size_t>(c)];
      }
      runSpan(st_.otherChain);
    }
  }
}

}  // namespace softgl::raster
