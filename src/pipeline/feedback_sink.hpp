#pragma once
// GL_FEEDBACK: primitives after clipping, culling and polygon mode are
// written to the feedback buffer as tokens and vertices (GL 1.5 §5.3);
// nothing is drawn.
#include "pipeline/feedback_buffer.hpp"
#include "pipeline/primitive_sink.hpp"

namespace softgl::pipeline {

// The feedback tokens (GL_POINT_TOKEN .. GL_PASS_THROUGH_TOKEN), written as floats.
enum FeedbackToken : unsigned {
  kPassThroughToken = 0x0700,
  kPointToken = 0x0701,
  kLineToken = 0x0702,
  kPolygonToken = 0x0703,
  kBitmapToken = 0x0704,
  kDrawPixelToken = 0x0705,
  kCopyPixelToken = 0x0706,
  kLineResetToken = 0x0707,
};

class FeedbackSink final : public PrimitiveSink {
 public:
  // `flat`: the plan's flat shading. The pipeline puts the provoking colour
  // on a primitive's first vertex only (all the rasterizer reads); feedback
  // reports it on every vertex, as flat shading replaces them all (§2.14.7).
  FeedbackSink(FeedbackBuffer& fb, bool flat) : fb_(fb), flat_(flat) {}
  void triangle(const raster::Vertex& a, const raster::Vertex& b, const raster::Vertex& c,
                float depthOffset) override;
  void line(const raster::Vertex& a, const raster::Vertex& b, float depthOffset) override;
  void point(const raster::Vertex& p, float depthOffset) override;
  // The next line is written as GL_LINE_RESET_TOKEN (the stipple counter restarts there).
  void resetLineStipple() override { reset_ = true; }

 private:
  void vertex(const raster::Vertex& v, const raster::Vertex& first);

  FeedbackBuffer& fb_;
  bool flat_;
  bool reset_ = false;
};

}  // namespace softgl::pipeline
