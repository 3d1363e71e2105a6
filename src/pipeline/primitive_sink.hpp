#pragma once
// Where the pipeline's window-space primitives go. Pipeline::draw() sends them
// to a raster::Rasterizer; tests capture them with a recording sink. One
// virtual call per primitive (never per vertex of a batch).
#include "raster/vertex.hpp"

namespace softgl::pipeline {

class PrimitiveSink {
 public:
  virtual ~PrimitiveSink() = default;
  virtual void triangle(const raster::Vertex& a, const raster::Vertex& b, const raster::Vertex& c,
                        float depthOffset) = 0;
  virtual void line(const raster::Vertex& a, const raster::Vertex& b, float depthOffset) = 0;
  virtual void point(const raster::Vertex& p, float depthOffset) = 0;
  virtual void resetLineStipple() = 0;
};

}  // namespace softgl::pipeline
