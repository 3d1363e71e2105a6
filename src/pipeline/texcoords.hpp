#pragma once
// Texture coordinates of the live units (GL 1.5 §2.11.4, §2.10.2): the
// current coordinates, generated components replaced, then the texture matrix.
#include <vector>

#include <glm/glm.hpp>

#include "pipeline/plan.hpp"
#include "pipeline/scratch_array.hpp"
#include "raster/vertex.hpp"

namespace softgl::pipeline {

struct TexCoordScratch {
  SoaArrays<float, 3> normal;      // eye-space normals (sphere/reflection/normal map)
  std::vector<glm::vec3> reflect;  // reflection vectors (sphere/reflection map)
  std::vector<glm::vec4> coord;    // one unit's (s,t,r,q)
};

// Makes `units` the units whose coordinates the vertex stage computes (the
// units a consumer reads): sets liveUnits, recordUnits (those not wholly
// generated, whose current coordinates glVertex records), needEye and
// needNormal from tp.units, which validate fills for every unit.
void selectCoordUnits(TexCoordPlan& tp, uint8_t units);

// Writes varyings kTexCoord0 + 4u .. +3 of win[0..batch.size()) for each unit in
// plan.texcoord.liveUnits. `eye` holds eye coordinates when plan.texcoord.needEye.
void texCoordVertices(const VertexPlan& plan, const VertexBatch& batch,
                      const std::vector<glm::dvec4>& eye, TexCoordScratch& s, raster::Vertex* win);

}  // namespace softgl::pipeline
