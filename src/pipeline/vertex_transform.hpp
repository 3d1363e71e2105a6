#pragma once
// Object -> eye -> clip coordinates, user clip distances and outcodes, and
// the perspective divide + viewport transform.
#include "pipeline/plan.hpp"
#include "pipeline/shaded_vertices.hpp"
#include "pipeline/vertex_batch.hpp"

namespace softgl::pipeline {

// Fills out's clip coordinates and outcodes, and out.eye / out.userDist when
// needed; out.count = batch.size().
void transformVertices(const VertexPlan& plan, const VertexBatch& batch, bool needEye,
                       ShadedVertices& out);

// Signed distance of a clip-space point to frustum plane p (0..6); inside >= 0.
inline double frustumDistance(const glm::dvec4& c, int p) {
  switch (p) {
    case 0:
      return c.w + c.x;
    case 1:
      return c.w - c.x;
    case 2:
      return c.w + c.y;
    case 3:
      return c.w - c.y;
    case 4:
      return c.w + c.z;
    case 5:
      return c.w - c.z;
    default:
      return c.w - kMinClipW;
  }
}

// Perspective division and viewport transform of a clip-space point that is
// inside the view volume (w > 0). Sets x, y, z and invW.
void toWindow(const VertexPlan& plan, const glm::dvec4& clip, raster::Vertex& v);

// toWindow for every vertex of the batch into sv.win (those outside the view
// volume get values nobody reads).
void windowVertices(const VertexPlan& plan, ShadedVertices& sv);

}  // namespace softgl::pipeline
