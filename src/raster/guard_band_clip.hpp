#pragma once
// Clipping of a triangle whose window coordinates exceed the fixed-point
// guard band, in window space, so that no coordinate can overflow the edge
// arithmetic. The pipeline clips to the view volume first; this is the
// safety net for anything that still arrives too large.
#include "raster/vertex.hpp"

namespace softgl::raster {

// Largest polygon the clip can produce from a triangle against 4 planes.
constexpr int kGuardClipMaxVertices = 7;

// Clips triangle (a, b, c) to the square |x|, |y| <= limit. New vertices get z
// and 1/w interpolated linearly in window space and varyings perspective-
// correctly (linearly if !perspective). The first output vertex carries a's
// varyings whenever a survives, so flat shading can use out[0]. Returns the
// vertex count (0, or 3..7).
int clipToGuardBand(const Vertex& a, const Vertex& b, const Vertex& c, double limit,
                    bool perspective, int varyingCount, Vertex out[kGuardClipMaxVertices]);

}  // namespace softgl::raster
