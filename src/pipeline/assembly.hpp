#pragma once
// Primitive assembly: how GL decomposes each of the ten primitive types into
// polygons, line segments and points (GL 1.5 §2.6.1), with the provoking
// vertex of table 2.9 and which vertices' edge flags count.
//
// Polygons are kept whole (a quad stays a quad) until after facing and the
// polygon mode are decided, so that GL_LINE mode outlines the quad, not its
// triangles. Filled polygons are then split into a fan around `pivot`:
//  - GL_QUADS pivot 1: triangles (v1,v2,v3)(v1,v3,v0), i.e. the diagonal v1-v3,
//    as Mesa's draw module (softpipe, llvmpipe) splits quads when the last
//    vertex is provoking: (v0,v1,v3)(v1,v2,v3).
//  - GL_QUAD_STRIP quad (v0,v1,v3,v2) pivot 0: the diagonal v0-v3, as Mesa.
//  - triangles, strips, fans and GL_POLYGON: a fan around the first vertex.
#include <cstdint>
#include <vector>

#include "pipeline/primitive.hpp"
#include "pipeline/vertex_batch.hpp"

namespace softgl::pipeline {

struct PolygonRef {
  uint32_t first;  // into Assembly::indices
  uint32_t count;
  uint32_t provoking;  // batch vertex index whose colour flat shading uses
  uint8_t pivot;       // fan pivot position within the polygon
  bool edgeFlags;      // honour the vertices' edge flags (else every edge is boundary)
};

struct LineRef {
  uint32_t a, b, provoking;
  bool resetStipple;  // before this segment (every GL_LINES segment, first of a strip)
};

struct Assembly {
  std::vector<uint32_t> indices;
  std::vector<PolygonRef> polygons;
  std::vector<LineRef> lines;
  std::vector<uint32_t> points;
  // Independent triangles and quads and GL_POLYGON take the vertices in
  // order: their polygons index 0, 1, 2, ... (kept between batches).
  bool inOrder = false;
  std::vector<uint32_t> identity;
  // What PolygonRef::first indexes.
  const uint32_t* polygonIndices() const { return inOrder ? identity.data() : indices.data(); }
};

// Fills `out` (cleared first) for `count` vertices of primitive type `prim`.
// Incomplete primitives are dropped as the specification says. `cont` says
// how the batch continues an earlier one of the same primitive: a line
// strip's or loop's first segment keeps the stipple, a loop's first vertex
// (held at index 0) is joined only by the closing segment, and an open loop
// is not closed yet.
void assemble(Primitive prim, uint32_t count, Assembly& out, const BatchContinuation& cont = {});

}  // namespace softgl::pipeline
