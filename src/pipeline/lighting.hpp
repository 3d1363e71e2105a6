#pragma once
// The GL 1.5 §2.14 fixed-function lighting model over a whole batch, four
// vertices at a time: one loop per light over the vertices, instantiated for
// the light's kind (local or infinite, spot or not), the viewer, uniform or
// per-vertex materials and whether a specular term can be non-zero.
#include <vector>

#include <glm/glm.hpp>

#include "pipeline/plan.hpp"
#include "pipeline/scratch_array.hpp"
#include "pipeline/shaded_vertices.hpp"
#include "pipeline/vertex_batch.hpp"

namespace softgl::pipeline {

// Per-batch arrays of one precision (float, or double for
// VertexPrecision::Double), one array per component.
template <class T>
struct LightingArrays {
  SoaArrays<T, 3> normal, eyePos, toViewer, accum, spec;
  SoaArrays<T, 4> ambient, diffuse, specular, emission;  // per-vertex materials
  ScratchArray<T> shininess;
};

struct LightingScratch {
  LightingArrays<float> f;
  LightingArrays<double> d;
};

// Transformed, rescaled or normalized eye-space normals of the batch's
// vertices (lane padding included); non-finite -> 0.
template <class T>
void transformNormals(const VertexPlan& plan, const VertexBatch& batch, SoaArrays<T, 3>& out);

// Where lightVertices writes one face's colours: vertex i's primary RGBA at
// base[i * stride + 0..3] and its secondary RGB at base[i * stride + 4..6];
// base[i * stride + 7] is overwritten as well (a raster::Vertex's fog slot,
// a LitColor's spare). There must be room for the batch's size rounded up to
// whole lane groups.
struct ColorTarget {
  float* base;
  std::size_t stride;
};

// The colour varyings of raster vertices, and a LitColor array.
ColorTarget colorTarget(raster::Vertex* win);
ColorTarget colorTarget(LitColor* colors);

// Front (and with two-sided lighting back) colours of every vertex of the
// batch into faces[0] (and faces[1]). `eye` holds eye coordinates when a
// light is local or the viewer is (lightingNeedsEye).
void lightVertices(const VertexPlan& plan, const VertexBatch& batch,
                   const std::vector<glm::dvec4>& eye, LightingScratch& scratch,
                   const ColorTarget faces[2]);
// The same into out.face[0] (and out.face[1]).
void lightVertices(const VertexPlan& plan, const VertexBatch& batch,
                   const std::vector<glm::dvec4>& eye, LightingScratch& scratch, LitColors& out);

// Whether lightVertices reads eye coordinates.
bool lightingNeedsEye(const VertexPlan& plan);

// Clamp to [0,1] with NaN -> 0, so that degenerate input yields finite colours.
inline float clampColor(float x) {
  return x > 0.0f ? (x < 1.0f ? x : 1.0f) : 0.0f;
}

}  // namespace softgl::pipeline
