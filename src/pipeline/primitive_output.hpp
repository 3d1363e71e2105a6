#pragma once
// The per-primitive back end of the pipeline: trivial accept/reject by
// outcodes, clipping, facing from the signed window-space area, culling,
// two-sided colour choice, polygon modes with edge flags, polygon offset,
// flat-shading colour of the provoking vertex, and the hand-off to a sink.
#include <vector>

#include "pipeline/assembly.hpp"
#include "pipeline/clipper.hpp"
#include "pipeline/plan.hpp"
#include "pipeline/primitive_sink.hpp"
#include "pipeline/shaded_vertices.hpp"

namespace softgl::pipeline {

struct OutputScratch {
  std::vector<ClipVertex> poly, clipScratch;
  std::vector<raster::Vertex> win;
  std::vector<double> w;
  std::vector<uint8_t> edge;
};

class PrimitiveOutput {
 public:
  PrimitiveOutput(const VertexPlan& plan, const ShadedVertices& sv,
                  const std::vector<uint8_t>& edgeFlags, PrimitiveSink& sink,
                  OutputScratch& scratch)
      : plan_(plan), sv_(sv), edgeFlags_(edgeFlags), sink_(sink), s_(scratch) {}

  void polygon(const uint32_t* idx, const PolygonRef& p);
  void line(const LineRef& l);
  void point(uint32_t i);

 private:
  // polygon() for kCount vertices (0: p.count), so that triangles run unrolled.
  template <uint32_t kCount>
  void polygonOf(const uint32_t* idx, const PolygonRef& p);
  void fillTriangle(uint32_t a, uint32_t b, uint32_t c, uint32_t provoking, bool back);
  void outline(const uint32_t* idx, const PolygonRef& p, uint16_t orCode, bool back,
               PolygonMode mode);
  void loadClipVertex(uint32_t i, bool edge, ClipVertex& cv) const;
  void loadWindow(uint32_t i, bool back, raster::Vertex& v) const;
  void clipToWindow(bool back);
  void applyFlat(raster::Vertex& v, uint32_t provoking, bool back) const;
  float offsetFor(const raster::Vertex* v, std::size_t n) const;
  bool edgeFlag(uint32_t i) const { return i >= edgeFlags_.size() || edgeFlags_[i] != 0; }

  const VertexPlan& plan_;
  const ShadedVertices& sv_;
  const std::vector<uint8_t>& edgeFlags_;
  PrimitiveSink& sink_;
  OutputScratch& s_;
};

// Polygon offset o = m * factor + r * units (GL 1.5 §3.5.5), m the maximum
// depth slope of the polygon through window vertices v[0..n).
float polygonOffset(const raster::Vertex* v, std::size_t n, float factor, float units,
                    int depthBits);

// invW of a primitive's vertices rescaled by a common factor when 1/w under-
// or overflows float; perspective-correct interpolation depends only on ratios.
void fixInvW(raster::Vertex* v, const double* w, std::size_t n);

}  // namespace softgl::pipeline
