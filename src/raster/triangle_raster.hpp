#pragma once
// The rows of a set-up triangle inside a rectangle, as spans through the
// state's polygon chain: the serial path passes the clip rectangle, a tile
// worker its tile. Spans are cut where the serial path cuts them (at the
// row's first covered pixel and every Span::kMax after), and further at the
// rectangle's sides, with each piece interpolated from its serial span's
// origin: a fragment's values do not depend on the rectangle.
#include "raster/raster_state.hpp"
#include "raster/triangle_planes.hpp"
#include "raster/triangle_setup.hpp"

namespace softgl::raster {

// Inclusive pixel bounds.
struct PixelBox {
  int x0, y0, x1, y1;
};

void rasterTriangleArea(const RasterState& st, const TriangleCoverage& cov, const TrianglePlanes& p,
                        float depthOffset, const PixelBox& area, Span& s, FragmentContext& fctx);

// Span::texDeriv for the triangle (only while a texture unit is live).
void setTriangleDerivatives(const TrianglePlanes& p, Span& s);

}  // namespace softgl::raster
