#pragma once
// Fixed-point triangle coverage (DESIGN.md): vertices snapped to 1/256 pixel,
// edge functions evaluated exactly in 64-bit integers at pixel centres
// (x + 0.5, y + 0.5), a tie rule so that a centre exactly on an edge shared by
// two triangles belongs to exactly one of them, whatever their windings.
//
// The coverage of a row is the set of pixels whose centre passes the three
// edge tests, in closed form: each edge bounds x by a quotient. row() divides
// per row; RowWalk steps the quotients from row to row with their remainders
// (one division per edge when the walk starts), which gives the same pixels.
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

  // Does every pixel centre of the rectangle (inclusive bounds) pass all
  // three edge tests? Then its rows need no edge arithmetic.
  bool coversRect(int x0, int y0, int x1, int y1) const;
  // Does no pixel centre of the rectangle pass? (Conservative: false when
  // unsure.)
  bool missesRect(int x0, int y0, int x1, int y1) const;

  int yMin = 0, yMax = -1;  // candidate rows (bounding box ∩ clip), inclusive
  int xMin = 0, xMax = -1;  // bounding box ∩ clip, inclusive
  // Snapped vertices in 1/256 pixel units, counter-clockwise (y up). When the
  // input was clockwise, the second and third vertices were swapped.
  int64_t X[3], Y[3];
  bool swapped = false;

  struct Edge {
    int64_t a, b, c;  // inside iff a*(Px-X0) + b*(Py-Y0) + c >= 0, 1/256 units
  };
  Edge edges[3];

  // Rows y0, y0 + 1, ... of the coverage, in order.
  class RowWalk {
   public:
    RowWalk(const TriangleCoverage& cov, int y0);
    // Covered pixels of the current row; false if none.
    bool row(int& x0, int& x1) const;
    void next();

   private:
    // floor(m / d) as q with remainder r in [0, d); m grows by qStep*d + rStep
    // a row. Horizontal edges (d == 0) keep m, the row test m >= 0.
    struct Bound {
      int64_t q, r, d, qStep, rStep;
    };
    Bound lo_[3], hi_[3], flat_[3];
    int nLo_ = 0, nHi_ = 0, nFlat_ = 0;
    int xMin_, xMax_;
  };

 private:
  // Edge value at the pixel centre (x, y), tie bias included.
  int64_t edgeAt(const Edge& e, int x, int y) const;
};

// Which edges own the pixel centres lying exactly on them. Checked against
// Mesa's softpipe and llvmpipe in window coordinates (y up).
bool edgeOwnsTies(int64_t dx, int64_t dy);

}  // namespace softgl::raster
