// Points, GL 1.5 §3.3. Non-antialiased: a square of the rounded size; odd
// sizes centre on the pixel holding the point, even sizes on the nearest
// pixel corner, the point taken on the 1/256 subpixel grid. Antialiased: the disc of diameter
// `size` (not rounded) around the point; each pixel's coverage is approximated by how far its
// centre lies inside the circle, clamp(r + 1/2 - distance, 0, 1), which is the exact area fraction
// for a straight edge crossing the pixel horizontally. Every fragment takes the vertex's values.
#include <algorithm>
#include <cmath>

#include "raster/fragment_values.hpp"
#include "raster/rasterizer.hpp"
#include "raster/subpixel.hpp"

namespace softgl::raster {

void Rasterizer::point(const Vertex& p, float depthOffset) {
  if (st_.fb == nullptr || st_.clip.w <= 0 || st_.clip.h <= 0) return;
  if (!finiteVertex(p, false) || !std::isfinite(depthOffset)) return;
  flushIfBinned();
  const float derived = st_.prim.pointSizePerVertex ? p.pointSize : st_.prim.pointSize;
  const float sf = std::isfinite(derived) ? derived : 1.0f;
  if (st_.prim.pointSmooth) return smoothPoint(p, sf, depthOffset);
  const int size = std::clamp(static_cast<int>(std::nearbyint(sf)), 1, 4096);
  const double bias = (size % 2 == 0) ? 0.5 : 0.0;
  // On the subpixel grid first: a point meant to lie on a pixel edge (x = 4
  // through float clip coordinates may arrive as 3.9999990) lands on it.
  const double fx = std::floor(snapToSubpixel(p.x) + bias) - size / 2;
  const double fy = std::floor(snapToSubpixel(p.y) + bias) - size / 2;
  // Clip in double: the point may be anywhere.
  const double cx0 = st_.clip.x, cy0 = st_.clip.y;
  const double xl = std::max(fx, cx0), xr = std::min(fx + size - 1, cx0 + st_.clip.w - 1);
  const double yl = std::max(fy, cy0), yr = std::min(fy + size - 1, cy0 + st_.clip.h - 1);
  if (xl > xr || yl > yr) return;
  FragmentValues f;
  f.z = double{p.z} + double{depthOffset};
  std::copy_n(p.v.begin(), st_.varyings, f.v);
  Span& s = span_;
  if (st_.texLive) s.texDeriv = TexDerivatives{};  // a point has no derivatives: rho = 0
  for (int y = static_cast<int>(yl); y <= static_cast<int>(yr); ++y) {
    for (int x = static_cast<int>(xl); x <= static_cast<int>(xr); x += Span::kMax) {
      s.x = x;
      s.y = y;
      s.count = std::min(Span::kMax, static_cast<int>(xr) - x + 1);
      for (int i = 0; i < s.count; ++i) putFragment(s, i, f, st_.varyings, st_.needZ, st_.depthMax);
      runSpan(st_.pointChain);
    }
  }
}

void Rasterizer::smoothPoint(const Vertex& p, float size, float depthOffset) {
  const double r = std::clamp(double{size}, 0.0, 4096.0) * 0.5;
  const double cx = p.x, cy = p.y;
  const double cx0 = st_.clip.x, cy0 = st_.clip.y;
  const double xl = std::max(std::floor(cx - r - 0.5), cx0);
  const double xr = std::min(std::ceil(cx + r + 0.5), cx0 + st_.clip.w - 1);
  const double yl = std::max(std::floor(cy - r - 0.5), cy0);
  const double yr = std::min(std::ceil(cy + r + 0.5), cy0 + st_.clip.h - 1);
  if (xl > xr || yl > yr) return;
  FragmentValues f;
  f.z = double{p.z} + double{depthOffset};
  std::copy_n(p.v.begin(), st_.varyings, f.v);
  Span& s = span_;
  for (int y = static_cast<int>(yl); y <= static_cast<int>(yr); ++y) {
    for (int x = static_cast<int>(xl); x <= static_cast<int>(xr); x += Span::kMax) {
      s.x = x;
      s.y = y;
      s.count = std::min(Span::kMax, static_cast<int>(xr) - x + 1);
      for (int i = 0; i < s.count; ++i) {
        const double dx = x + i + 0.5 - cx, dy = y + 0.5 - cy;
        const double c = std::clamp(r + 0.5 - std::sqrt(dx * dx + dy * dy), 0.0, 1.0);
        putFragment(s, i, f, st_.varyings, st_.needZ, st_.depthMax);
        s.live[i] = c > 0.0 ? 1 : 0;
        s.coverage[i] = static_cast<float>(c);
      }
      runSpan(st_.pointChain);
    }
  }
}

}  // namespace softgl::raster
