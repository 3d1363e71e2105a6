// Filled triangles: fixed-point coverage (triangle_setup), attribute planes,
// spans of at most Span::kMax fragments through the polygon stage chain.
#include <algorithm>
#include <cmath>
#include <cstring>

#include "raster/framebuffer_access.hpp"
#include "raster/guard_band_clip.hpp"
#include "raster/rasterizer.hpp"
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
  TriangleCoverage cov;
  if (!cov.setup(a, b, c, clip_)) return;
  const Vertex& v0 = a;
  const Vertex& v1 = cov.swapped ? c : b;
  const Vertex& v2 = cov.swapped ? b : c;

  constexpr double kUnit = 1.0 / kSubpixelOne;
  const double x0 = static_cast<double>(cov.X[0]) * kUnit,
               y0 = static_cast<double>(cov.Y[0]) * kUnit;
  PlaneSolver ps{};
  ps.e1x = static_cast<double>(cov.X[1] - cov.X[0]) * kUnit;
  ps.e1y = static_cast<double>(cov.Y[1] - cov.Y[0]) * kUnit;
  ps.e2x = static_cast<double>(cov.X[2] - cov.X[0]) * kUnit;
  ps.e2y = static_cast<double>(cov.Y[2] - cov.Y[0]) * kUnit;
  ps.invDet = 1.0 / (ps.e1x * ps.e2y - ps.e2x * ps.e1y);

  // z is linear in window space (GL 1.5 §3.5.1), the offset added per fragment.
  const Plane zp = ps.solve(v0.z, v1.z, v2.z);
  const int nv = varyings_;
  // Flat shading holds the colours (GL 1.5 §2.14.7); fog and texture
  // coordinates are still interpolated.
  const int nFlat = prim_.flatShade ? std::min(nv, static_cast<int>(kFog)) : 0;
  const bool persp = prim_.perspective;
  Plane vp[kVaryingCount];
  Plane qp;
  if (persp) {
    qp = ps.solve(v0.invW, v1.invW, v2.invW);
    for (int k = nFlat; k < nv; ++k)
      vp[k] = ps.solve(double{v0.v[k]} * double{v0.invW}, double{v1.v[k]} * double{v1.invW},
                       double{v2.v[k]} * double{v2.invW});
  } else {
    for (int k = nFlat; k < nv; ++k) vp[k] = ps.solve(v0.v[k], v1.v[k], v2.v[k]);
  }
  const bool interpolateAny = nFlat < nv;
  if (texLive_) setTriangleDerivatives(vp, qp, persp, nv);

  Span& s = span_;
  const FragmentChain& chain = polygonChain_;
  for (int y = cov.yMin; y <= cov.yMax; ++y) {
    int xl = 0, xr = 0;
    if (!cov.row(y, xl, xr)) continue;
    const double oy = y + 0.5 - y0;
    for (int xs = xl; xs <= xr; xs += Span::kMax) {
      const int n = std::min(Span::kMax, xr - xs + 1);
      const double ox = xs + 0.5 - x0;
      s.x = xs;
      s.y = y;
      s.count = n;
      std::memset(s.live, 1, static_cast<std::size_t>(n));
      if (needZ_) {
        const double zs = zp.at(ox, oy) + double{depthOffset};
        for (int i = 0; i < n; ++i) s.z[i] = quantizeDepth(zs + i * zp.dx, depthMax_);
      }
      for (int k = 0; k < nFlat; ++k) std::fill_n(s.var[k], n, a.v[k]);
      if (interpolateAny && persp) {
        const auto qs = static_cast<float>(qp.at(ox, oy)), dq = static_cast<float>(qp.dx);
        for (int i = 0; i < n; ++i) s.w[i] = 1.0f / (qs + static_cast<float>(i) * dq);
        for (int k = nFlat; k < nv; ++k) {
          const auto fs = static_cast<float>(vp[k].at(ox, oy)), df = static_cast<float>(vp[k].dx);
          float* out = s.var[k];
          for (int i = 0; i < n; ++i) out[i] = (fs + static_cast<float>(i) * df) * s.w[i];
        }
      } else if (interpolateAny) {
        for (int k = nFlat; k < nv; ++k) {
          const auto fs = static_cast<float>(vp[k].at(ox, oy)), df = static_cast<float>(vp[k].dx);
          float* out = s.var[k];
          for (int i = 0; i < n; ++i) out[i] = fs + static_cast<float>(i) * df;
        }
      }
      runSpan(chain);
    }
  }
}

}  // namespace softgl::raster
