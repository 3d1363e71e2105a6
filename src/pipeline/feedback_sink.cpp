#include "pipeline/feedback_sink.hpp"

namespace softgl::pipeline {

void putFeedbackVertex(FeedbackBuffer& fb, const raster::Vertex& v) {
  fb.put(v.x);
  fb.put(v.y);
  if (fb.type == FeedbackType::D2) return;
  fb.put(v.z);
  if (fb.type == FeedbackType::D4ColorTexture) fb.put(1.0f / v.invW);  // clip w
  if (fb.type == FeedbackType::D3) return;
  for (int k = raster::kColorR; k <= raster::kColorA; ++k) fb.put(v.v[std::size_t(k)]);
  if (fb.type == FeedbackType::D3Color) return;
  for (int k = 0; k < 4; ++k) fb.put(v.v[std::size_t(raster::kTexCoord0 + k)]);
}

void FeedbackSink::vertex(const raster::Vertex& v, const raster::Vertex& first) {
  if (!flat_) return putFeedbackVertex(fb_, v);
  raster::Vertex f = v;
  for (int k = raster::kColorR; k <= raster::kSecondaryB; ++k)
    f.v[std::size_t(k)] = first.v[std::size_t(k)];
  putFeedbackVertex(fb_, f);
}

// Polygon offset is a rasterization stage (§3.5.5): feedback reports the
// unoffset depth.
void FeedbackSink::triangle(const raster::Vertex& a, const raster::Vertex& b,
                            const raster::Vertex& c, float) {
  fb_.put(float(kPolygonToken));
  fb_.put(3.0f);
  putFeedbackVertex(fb_, a);
  vertex(b, a);
  vertex(c, a);
}

void FeedbackSink::line(const raster::Vertex& a, const raster::Vertex& b, float) {
  fb_.put(float(reset_ ? kLineResetToken : kLineToken));
  reset_ = false;
  putFeedbackVertex(fb_, a);
  vertex(b, a);
}

void FeedbackSink::point(const raster::Vertex& p, float) {
  fb_.put(float(kPointToken));
  putFeedbackVertex(fb_, p);
}

}  // namespace softgl::pipeline
