#pragma once
// The GL 1.5 §2.14 fixed-function lighting model, per vertex, over a whole
// batch in arrays: one loop per light over the vertices.
#include <vector>

#include <glm/glm.hpp>

#include "pipeline/plan.hpp"
#include "pipeline/vertex_batch.hpp"

namespace softgl::pipeline {

struct LitColors {
  // [0] front, [1] back (back only when plan.twoSide). Clamped to [0,1].
  std::vector<glm::vec4> color[2];
  std::vector<glm::vec3> secondary[2];  // the specular term when plan.separateSpecular, else 0
};

// Per-batch scratch buffers, reused between draws.
struct LightingScratch {
  std::vector<glm::vec3> normal, eyePos;
  std::vector<glm::vec3> accum, spec;
  std::vector<glm::vec4> ambient, diffuse, specular, emission;  // per-vertex materials
  std::vector<float> shininess;
};

// Transformed, rescaled or normalized eye-space normals; non-finite -> 0.
void transformNormals(const VertexPlan& plan, const VertexBatch& batch,
                      std::vector<glm::vec3>& out);

void lightVertices(const VertexPlan& plan, const VertexBatch& batch,
                   const std::vector<glm::dvec4>& eye, LightingScratch& scratch, LitColors& out);

// Clamp to [0,1] with NaN -> 0, so that degenerate input yields finite colours.
inline float clampColor(float x) {
  return x > 0.0f ? (x < 1.0f ? x : 1.0f) : 0.0f;
}

}  // namespace softgl::pipeline
