#pragma once
// Fixed-point triangle coverage (DESIGN.md): vertices snapped to 1/256 pixel,
// edge functions evaluated exactly in 64-bit integers at pixel centres
// (x + 0.5, y + 0.5), a tie rule so that a centre exactly on an edge shared by
// two triangles belongs to exactly one of them, whatever their windings.
//
// The coverage of a row is computed in closed form (an integer division per
// edge), which is exactly the set of pixels whose centre passes the three
// edge tests; both the rasterizer and the tests use this class.
#include <cstdint>

#include "raster/plan.hpp"
#include "raster/subpixel.hpp"
#include "raster/vertex.hpp"

namespace softgl::raster {

// Largest |window coordinate| the fixed-point setup accepts. Edge products
// stay below 2^61: |X| < 2^29 in 1/256 units, differences < 2^30.
constexpr double kGuardBand = 2097152.0;  // 2^21 pixels

struct TriangleCoverage {
  // Snaps the vertices and sets up the edges. Returns false if the triangle
  // covers no pixel centre inside `clip` (or is degenerate, non-finite or
  // outside the guard band). `clip` must lie inside [0, 2^24) in both axes.
  bool setup(const Vertex& a, const Vertex& b, const Vertex& c, const RectI& clip);

  // Covered pixels of row y, inclusive [x0, x1], within the clip rectangle.
  // Returns false if the row has none.
  bool row(int y, int& x0, int& x1) const;

  int yMin = 0, yMax = -1;  // candidate rows (bounding box ∩ clip), inclusive
  int xMin = 0, xMax = -1;  // bounding box ∩ clip, inclusive
  // Snapped vertices in 1/256 pixel units, counter-clockwise (y up). When the
  // input was clockwise, the second and third vertices were swapped.
  int64_t X[3] = {}, Y[3] = {};
  bool swapped = false;

 private:
  struct Edge {
    int64_t a, b, c;  // inside iff a*(Px-X0) + b*(Py-Y0) + c >= 0, 1/256 units
  };
  Edge edges_[3] = {};
};

// Which edges own the pixel centres lying exactly on them. Checked against
// Mesa's softpipe and llvmpipe in window coordinates (y up).
bool edgeOwnsTies(int64_t dx, int64_t dy);

}  // namespace softgl::raster
