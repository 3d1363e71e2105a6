#pragma once
// The fog varying of each vertex (GL 1.5 §3.10): the fog coordinate, or with
// per-vertex fog (GL_FOG_HINT FASTEST) the fog factor it gives.
#include "pipeline/fog_plan.hpp"
#include "pipeline/shaded_vertices.hpp"
#include "pipeline/vertex_batch.hpp"

namespace softgl::pipeline {

// Fills sv.win[i].v[kFog]; sv.eye must hold eye coordinates unless the plan
// takes the fog coordinate.
void setFog(const FogPlan& plan, const VertexBatch& batch, ShadedVertices& sv);

// f for coordinate c (unclamped), as the fragment stage computes it.
float fogFactor(const FogPlan& plan, float c);

}  // namespace softgl::pipeline
