#pragma once
// The geometry pipeline: transform, lighting, user and view-volume clipping in
// homogeneous coordinates, perspective division and viewport, facing and
// culling, polygon modes and primitive assembly, then hand-off to the
// rasterizer. Scratch buffers live in the Pipeline object and are reused.
#include <memory>

#include "pipeline/plan.hpp"
#include "pipeline/primitive.hpp"
#include "pipeline/primitive_sink.hpp"
#include "pipeline/vertex_batch.hpp"
#include "raster/rasterizer.hpp"

namespace softgl::pipeline {

struct ShadedPoint;  // pipeline/shaded_point.hpp

class Pipeline {
 public:
  // Draws the batch as one primitive of the given type (one glBegin/glEnd).
  void draw(const VertexPlan& plan, Primitive prim, const VertexBatch& batch,
            raster::Rasterizer& rast);
  // The same, with the window-space primitives sent to any sink (tests,
  // later select/feedback).
  void drawTo(const VertexPlan& plan, Primitive prim, const VertexBatch& batch,
              PrimitiveSink& sink);
  // The first vertex of the batch through the vertex stages only (transform,
  // lighting, texture coordinates, clipping test): glRasterPos.
  void shadePoint(const VertexPlan& plan, const VertexBatch& batch, ShadedPoint& out);

 private:
  struct Impl;
  struct ImplDeleter {
    void operator()(Impl*) const;
  };
  std::unique_ptr<Impl, ImplDeleter> impl_;
};

}  // namespace softgl::pipeline
