#pragma once
// Shared helpers for the pipeline unit tests: a recording primitive sink and
// builders for plans and batches.
#include <cmath>
#include <vector>

#include <glm/glm.hpp>

#include "pipeline/pipeline.hpp"
#include "pipeline/primitive_sink.hpp"

namespace softgl::pipeline::test {

struct RecordedTriangle {
  raster::Vertex v[3];
  float offset;
  double area2() const {  // twice the signed window area
    const double x0 = v[0].x, y0 = v[0].y, x1 = v[1].x, y1 = v[1].y, x2 = v[2].x, y2 = v[2].y;
    return (x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0);
  }
};
struct RecordedLine {
  raster::Vertex v[2];
  float offset;
};
struct RecordedPoint {
  raster::Vertex v;
  float offset;
};

class RecordingSink final : public PrimitiveSink {
 public:
  std::vector<RecordedTriangle> triangles;
  std::vector<RecordedLine> lines;
  std::vector<RecordedPoint> points;
  std::vector<char> events;  // 'T', 'L', 'P', 'R' (stipple reset) in call order

  void triangle(const raster::Vertex& a, const raster::Vertex& b, const raster::Vertex& c,
                float depthOffset) override {
    triangles.push_back({{a, b, c}, depthOffset});
    events.push_back('T');
  }
  void line(const raster::Vertex& a, const raster::Vertex& b, float depthOffset) override {
    lines.push_back({{a, b}, depthOffset});
    events.push_back('L');
  }
  void point(const raster::Vertex& p, float depthOffset) override {
    points.push_back({p, depthOffset});
    events.push_back('P');
  }
  void resetLineStipple() override { events.push_back('R'); }

  double totalArea() const {
    double a = 0;
    for (const auto& t : triangles) a += 0.5 * std::fabs(t.area2());
    return a;
  }
};

// One draw through a fresh pipeline, recorded.
inline RecordingSink draw(const VertexPlan& plan, Primitive prim, const VertexBatch& batch) {
  Pipeline pipeline;
  RecordingSink sink;
  pipeline.drawTo(plan, prim, batch, sink);
  return sink;
}

// Identity transforms and a 100x100 viewport at the origin: clip x in [-1,1]
// maps to window x in [0,100].
inline VertexPlan basicPlan() {
  VertexPlan p;
  p.viewportW = 100;
  p.viewportH = 100;
  return p;
}

// Appends a vertex with all attributes (texture coordinates left empty).
inline void addVertex(VertexBatch& b, glm::vec4 pos, glm::vec4 color = glm::vec4(1.0f),
                      glm::vec3 normal = glm::vec3(0, 0, 1), bool edge = true) {
  b.position.push_back(pos);
  b.color.push_back(color);
  b.normal.push_back(normal);
  b.edgeFlag.push_back(edge ? 1 : 0);
}

inline void addVertex(VertexBatch& b, float x, float y, float r = 1.0f) {
  addVertex(b, glm::vec4(x, y, 0, 1), glm::vec4(r, 0, 0, 1));
}

}  // namespace softgl::pipeline::test
