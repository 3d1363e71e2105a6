// Non-antialiased points, GL 1.5 §3.3: a square of the rounded size; odd
// sizes centre on the pixel holding the point, even sizes on the nearest
// pixel corner. Every fragment takes the vertex's values.
#include <cmath>

#include "raster/fragment_values.hpp"
#include "raster/rasterizer.hpp"

namespace softgl::raster {

void Rasterizer::point(const Vertex& p, float depthOffset) {
  if (fb_ == nullptr || clip_.w <= 0 || clip_.h <= 0) return;
  if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z) ||
      !std::isfinite(depthOffset))
    return;
  const float sf = std::isfinite(prim_.pointSize) ? prim_.pointSize : 1.0f;
  const int size = std::clamp(static_cast<int>(std::nearbyint(sf)), 1, 4096);
  const double bias = (size % 2 == 0) ? 0.5 : 0.0;
  const double fx = std::floor(double{p.x} + bias) - size / 2;
  const double fy = std::floor(double{p.y} + bias) - size / 2;
  // Clip in double: the point may be anywhere.
  const double cx0 = clip_.x, cy0 = clip_.y;
  const double xl = std::max(fx, cx0), xr = std::min(fx + size - 1, cx0 + clip_.w - 1);
  const double yl = std::max(fy, cy0), yr = std::min(fy + size - 1, cy0 + clip_.h - 1);
  if (xl > xr || yl > yr) return;
  FragmentValues f;
  f.z = double{p.z} + double{depthOffset};
  std::copy_n(p.v.begin(), varyings_, f.v);
  Span& s = span_;
  if (texLive_) s.texDeriv = TexDerivatives{};  // a point has no derivatives: rho = 0
  for (int y = static_cast<int>(yl); y <= static_cast<int>(yr); ++y) {
    for (int x = static_cast<int>(xl); x <= static_cast<int>(xr); x += Span::kMax) {
      s.x = x;
      s.y = y;
      s.count = std::min(Span::kMax, static_cast<int>(xr) - x + 1);
      for (int i = 0; i < s.count; ++i) putFragment(s, i, f, varyings_, needZ_, depthMax_);
      runSpan(otherChain_);
    }
  }
}

}  // namespace softgl::raster
