// Filled triangles: fixed-point coverage (triangle_setup), attribute planes,
// spans of at most Span::kMax fragments through the polygon stage chain.
#include <algorithm>
#include <cmath>
#include <cstring>

#include "raster/framebuffer_access.hpp"
#include "raster/guard_band_clip.hpp"
#include "raster/rasterizer.hpp"
#include "raster/triangle_planes.hpp"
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

bool finiteVertex(const Vertex& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z) && std::isfinite(v.invW);
}

bool insideGuardBand(const Vertex& v) {
  return std::fabs(double{v.x}) <= kGuardBand && std::fabs(double{v.y}) <= kGuardBand;
}

// Clipped pieces are cut well inside the guard band.
constexpr double kGuardClipLimit = kGuardBand / 2;

}  // namespace

void Rasterizer::setTriangleDerivatives(const TrianglePlane* vp, const TrianglePlane& qp,
                                        bool persp, int nv) {
  TexDerivatives& d = span_.texDeriv;
  d.perspective = persp;
  d.qdx = persp ? static_cast<float>(qp.dx) : 0.0f;
  d.qdy = persp ? static_cast<float>(qp.dy) : 0.0f;
  for (int k = kTexCoord0; k < nv; ++k) {
    d.dx[static_cast<std::size_t>(k - kTexCoord0)] = static_cast<float>(vp[k].dx);
    d.dy[static_cast<std::size_t>(k - kTexCoord0)] = static_cast<float>(vp[k].dy);
  }
}

void Rasterizer::triangle(const Vertex& a, const Vertex& b, const Vertex& c, float depthOffset) {
  if (fb_ == nullptr || clip_.w <= 0 || clip_.h <= 0) return;
  if (!finiteVertex(a) || !finiteVertex(b) || !finiteVertex(c) || !std::isfinite(depthOffset))
    return;
  if (!insideGuardBand(a) || !insideGuardBand(b) || !insideGuardBand(c)) {
    Vertex poly[kGuardClipMaxVertices];
    const int n = clipToGuardBand(a, b, c, kGuardClipLimit, prim_.perspective, varyings_, poly);
    Vertex first = poly[0];
    if (prim_.flatShade) std::copy_n(a.v.begin(), kFog, first.v.begin());  // a's colours
    for (int i = 1; i + 1 < n; ++i) triangle(first, poly[i], poly[i + 1], depthOffset);
    return;
  }
  if (prim_.polygonSmooth) return smoothTriangle(a, b, c, depthOffset);
  TriangleCoverage cov;
  if (!cov.setup(a, b, c, clip_)) return;
  const Vertex& v0 = a;
  const Vertex& v1 = cov.swapped ? c : b;
  const Vertex& v2 = cov.swapped ? b : c;

  constexpr double kUnit = 1.0 / kSubpixelOne;
  std::array<double, 3> x{}, y{};
  for (std::size_t i = 0; i < 3; ++i) {
    x[i] = static_cast<double>(cov.X[i]) * kUnit;
    y[i] = static_cast<double>(cov.Y[i]) * kUnit;
  }
  TrianglePlanes p;
  setupTrianglePlanes(v0, v1, v2, x, y, a, varyings_, prim_.flatShade, prim_.perspective, p);
  if (texLive_) setTriangleDerivatives(p.v.data(), p.q, p.perspective, p.varyings);

  Span& s = span_;
  for (int row = cov.yMin; row <= cov.yMax; ++row) {
    int xl = 0, xr = 0;
    if (!cov.row(row, xl, xr)) continue;
    for (int xs = xl; xs <= xr; xs += Span::kMax) {
      s.x = xs;
      s.y = row;
      s.count = std::min(Span::kMax, xr - xs + 1);
      std::memset(s.live, 1, static_cast<std::size_t>(s.count));
      fillTriangleSpan(p, s, needZ_, depthMax_, double{depthOffset}, false);
      runSpan(polygonChain_);
    }
  }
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
                      double depthOffset, bool clampQ) {
  const int n = s.count;
  const double ox = s.x + 0.5 - p.x0, oy = s.y + 0.5 - p.y0;
  if (needZ) {
    const double zs = p.z.at(ox, oy) + depthOffset;
    for (int i = 0; i < n; ++i) s.z[i] = quantizeDepth(zs + i * p.z.dx, depthMax);
  }
  for (int k = 0; k < p.flat; ++k)
    std::fill_n(s.var[k], n, p.flatValues[static_cast<std::size_t>(k)]);
  if (p.flat >= p.varyings) return;
  if (p.perspective) {
    const auto qs = static_cast<float>(p.q.at(ox, oy)), dq = static_cast<float>(p.q.dx);
    if (clampQ) {
      for (int i = 0; i < n; ++i)
        s.w[i] = 1.0f / std::clamp(qs + static_cast<float>(i) * dq, p.qMin, p.qMax);
    } else {
      for (int i = 0; i < n; ++i) s.w[i] = 1.0f / (qs + static_cast<float>(i) * dq);
    }
    for (int k = p.flat; k < p.varyings; ++k) {
      const TrianglePlane& f = p.v[static_cast<std::size_t>(k)];
      const auto fs = static_cast<float>(f.at(ox, oy)), df = static_cast<float>(f.dx);
      float* out = s.var[k];
      for (int i = 0; i < n; ++i) out[i] = (fs + static_cast<float>(i) * df) * s.w[i];
    }
  } else {
    for (int k = p.flat; k < p.varyings; ++k) {
      const TrianglePlane& f = p.v[static_cast<std::size_t>(k)];
      const auto fs = static_cast<float>(f.at(ox, oy)), df = static_cast<float>(f.dx);
      float* out = s.var[k];
      for (int i = 0; i < n; ++i) out[i] = fs + static_cast<float>(i) * df;
    }
  }
}

}  // namespace softgl::raster
