#pragma once
// The attribute planes of a triangle and the fill of one span from them,
// shared by aliased triangles (triangle.cpp) and GL_POLYGON_SMOOTH
// (triangle_smooth.cpp).
#include <array>

#include "raster/rasterizer.hpp"

namespace softgl::raster {

struct TrianglePlanes {
  double x0 = 0, y0 = 0;  // the origin of the planes: the first vertex, snapped
  TrianglePlane z, q;     // window z; 1/w (perspective only)
  std::array<TrianglePlane, kVaryingCount> v;
  int varyings = 4;  // slots filled
  int flat = 0;      // leading slots held from the first vertex (flat shading)
  bool perspective = true;
  float qMin = 0, qMax = 0;  // 1/w over the vertices (clampQ keeps 1/w inside)
  std::array<float, kVaryingCount> flatValues{};
};

// Planes through v0, v1, v2 at the snapped window positions (x[i], y[i]).
// `flatFrom` supplies the held colours under flat shading.
void setupTrianglePlanes(const Vertex& v0, const Vertex& v1, const Vertex& v2,
                         const std::array<double, 3>& x, const std::array<double, 3>& y,
                         const Vertex& flatFrom, int varyings, bool flatShade, bool perspective,
                         TrianglePlanes& p);

// z and varyings of fragments (xs .. xs + s.count - 1, y) at their pixel
// centres. `clampQ`: centres may lie outside the triangle (smooth polygons),
// where the 1/w plane could reach zero; it is held inside the vertices' range.
// `first`: the span is the part from index `first` of a span that starts at
// xs - first, and its values are those that span would get (tiles cut spans;
// a fragment's values must not depend on where).
void fillTriangleSpan(const TrianglePlanes& p, Span& s, bool needZ, uint32_t depthMax,
                      double depthOffset, bool clampQ, int first = 0);

}  // namespace softgl::raster
