#include "pipeline/assembly.hpp"

#include <initializer_list>

namespace softgl::pipeline {

namespace {

void addPolygon(Assembly& out, std::initializer_list<uint32_t> idx, uint32_t provoking,
                uint8_t pivot, bool edgeFlags) {
  const auto first = uint32_t(out.indices.size());
  out.indices.insert(out.indices.end(), idx);
  out.polygons.push_back({first, uint32_t(idx.size()), provoking, pivot, edgeFlags});
}

void identityIndices(Assembly& out, uint32_t n) {
  out.inOrder = true;
  for (auto i = uint32_t(out.identity.size()); i < n; ++i) out.identity.push_back(i);
}

}  // namespace

void assemble(Primitive prim, uint32_t n, Assembly& out, const BatchContinuation& cont) {
  out.inOrder = false;
  out.indices.clear();
  out.polygons.clear();
  out.lines.clear();
  out.points.clear();
  switch (prim) {
    case Primitive::Points:
      for (uint32_t i = 0; i < n; ++i) out.points.push_back(i);
      break;
    case Primitive::Lines:
      for (uint32_t i = 0; i + 1 < n; i += 2) out.lines.push_back({i, i + 1, i + 1, true});
      break;
    case Primitive::LineStrip:
    case Primitive::LineLoop: {
      if (n < 2) break;
      const bool loop = prim == Primitive::LineLoop;
      const uint32_t start = loop && cont.loopHead ? 1 : 0;
      for (uint32_t i = start; i + 1 < n; ++i)
        out.lines.push_back({i, i + 1, i + 1, i == start && !cont.strip});
      // The closing segment's provoking vertex is the first (table 2.9).
      if (loop && !cont.open) out.lines.push_back({n - 1, 0, 0, false});
      break;
    }
    case Primitive::Triangles:
      identityIndices(out, n);
      for (uint32_t i = 0; i + 2 < n; i += 3) out.polygons.push_back({i, 3, i + 2, 0, true});
      break;
    case Primitive::TriangleStrip:
      // Odd triangles swap their first two vertices so all share one winding.
      for (uint32_t i = 0; i + 2 < n; ++i) {
        if (i % 2 == 0)
          addPolygon(out, {i, i + 1, i + 2}, i + 2, 0, false);
        else
          addPolygon(out, {i + 1, i, i + 2}, i + 2, 0, false);
      }
      break;
    case Primitive::TriangleFan:
      for (uint32_t i = 1; i + 1 < n; ++i) addPolygon(out, {0, i, i + 1}, i + 1, 0, false);
      break;
    case Primitive::Quads:
      identityIndices(out, n);
      for (uint32_t i = 0; i + 3 < n; i += 4) out.polygons.push_back({i, 4, i + 3, 1, true});
      break;
    case Primitive::QuadStrip:
      for (uint32_t i = 0; i + 3 < n; i += 2)
        addPolygon(out, {i, i + 1, i + 3, i + 2}, i + 3, 0, false);
      break;
    case Primitive::Polygon:
      if (n < 3) break;
      identityIndices(out, n);
      out.polygons.push_back({0, n, 0, 0, true});
      break;
  }
}

}  // namespace softgl::pipeline
