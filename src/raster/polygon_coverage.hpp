#pragma once
// Coverage of pixel squares by a triangle, for GL_POLYGON_SMOOTH (GL 1.5
// §3.5.6): a fragment wherever the interior meets the pixel's square, its
// coverage the area of the intersection. Two ways, chosen by
// GL_POLYGON_SMOOTH_HINT:
// - exact: the square clipped by the edges that cross it, area by the
//   shoelace formula (NICEST, DONT_CARE);
// - separable: the product over the edges of clamp(d + 1/2), d the signed
//   distance of the pixel centre to the edge line (FASTEST). Exact for
//   axis-aligned edges away from the corners, off by a few percent on
//   diagonal edges and near vertices, and far too large on slivers thinner
//   than a pixel (each edge alone seems to cover half the pixel).
#include <array>

namespace softgl::raster {

class TriangleSquareCoverage {
 public:
  // Window-space vertices, either winding. False when degenerate.
  bool setup(const std::array<double, 3>& x, const std::array<double, 3>& y);

  // Pixels of row y whose squares meet the triangle's area: [x0, x1].
  // False when none.
  bool rowRange(int y, int& x0, int& x1) const;

  // Coverage in [0, 1] of the square [px, px + 1] x [py, py + 1].
  double exact(int px, int py) const;
  double separable(int px, int py) const;

  int yMin = 0, yMax = -1;  // rows whose squares may meet the triangle

 private:
  struct Edge {
    double a, b, c;  // a*x + b*y + c: the signed distance, positive inside
    double reach;    // (|a| + |b|) / 2: largest |distance change| from the centre to a corner
  };
  std::array<Edge, 3> e_{};
  std::array<double, 3> x_{}, y_{};
};

}  // namespace softgl::raster
