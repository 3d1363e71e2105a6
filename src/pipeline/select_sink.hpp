#pragma once
// GL_SELECT: every primitive that reaches the sink (after clipping and
// culling) intersects the view volume and records a hit; nothing is drawn.
#include "pipeline/primitive_sink.hpp"
#include "pipeline/select_hits.hpp"

namespace softgl::pipeline {

class SelectSink final : public PrimitiveSink {
 public:
  explicit SelectSink(SelectHits& hits) : hits_(hits) {}
  void triangle(const raster::Vertex& a, const raster::Vertex& b, const raster::Vertex& c,
                float) override {
    hits_.add(a.z);
    hits_.add(b.z);
    hits_.add(c.z);
  }
  void line(const raster::Vertex& a, const raster::Vertex& b, float) override {
    hits_.add(a.z);
    hits_.add(b.z);
  }
  void point(const raster::Vertex& p, float) override { hits_.add(p.z); }
  void resetLineStipple() override {}

 private:
  SelectHits& hits_;
};

}  // namespace softgl::pipeline
