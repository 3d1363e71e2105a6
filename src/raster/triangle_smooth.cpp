// GL_POLYGON_SMOOTH (GL 1.5 §3.5.6): every pixel whose square meets the
// triangle becomes a fragment; its coverage (polygon_coverage.hpp) multiplies
// alpha in the chain's coverage stage. Attributes are taken at the pixel
// centre, inside the triangle or not. Polygons reach the rasterizer as
// triangles, so a pixel on an edge shared inside a polygon (a quad's
// diagonal) gets one fragment from each side, their coverages summing to the
// pixel's: blended with GL_SRC_ALPHA_SATURATE, GL_ONE (the blending §3.5.6
// antialiasing expects), the sum is exact.
#include <algorithm>
#include <cmath>

#include "raster/polygon_coverage.hpp"
#include "raster/triangle_planes.hpp"
#include "raster/triangle_raster.hpp"
#include "raster/triangle_setup.hpp"

namespace softgl::raster {

void Rasterizer::smoothTriangle(const Vertex& a, const Vertex& b, const Vertex& c,
                                float depthOffset) {
  // The same 1/256 pixel snapping as aliased triangles.
  const std::array<double, 3> x = {snapToSubpixel(a.x), snapToSubpixel(b.x), snapToSubpixel(c.x)};
  const std::array<double, 3> y = {snapToSubpixel(a.y), snapToSubpixel(b.y), snapToSubpixel(c.y)};
  TriangleSquareCoverage cov;
  if (!cov.setup(x, y)) return;
  TrianglePlanes p;
  setupTrianglePlanes(a, b, c, x, y, a, st_.varyings, st_.prim.flatShade, st_.prim.perspective, p);
  if (st_.texLive) setTriangleDerivatives(p, span_);

  const bool exact = st_.prim.polygonSmoothExact;
  const int y0 = std::max(cov.yMin, st_.clip.y),
            y1 = std::min(cov.yMax, st_.clip.y + st_.clip.h - 1);
  Span& s = span_;
  for (int row = y0; row <= y1; ++row) {
    int xl = 0, xr = 0;
    if (!cov.rowRange(row, xl, xr)) continue;
    xl = std::max(xl, st_.clip.x);
    xr = std::min(xr, st_.clip.x + st_.clip.w - 1);
    for (int xs = xl; xs <= xr; xs += Span::kMax) {
      s.x = xs;
      s.y = row;
      s.count = std::min(Span::kMax, xr - xs + 1);
      bool any = false;
      for (int i = 0; i < s.count; ++i) {
        const double f = exact ? cov.exact(xs + i, row) : cov.separable(xs + i, row);
        s.coverage[i] = static_cast<float>(f);
        s.live[i] = f > 0.0 ? 1 : 0;
        any = any || f > 0.0;
      }
      if (!any) continue;
      fillTriangleSpan(p, s, st_.needZ, st_.depthMax, double{depthOffset}, true);
      runSpan(st_.polygonChain);
    }
  }
}

}  // namespace softgl::raster
