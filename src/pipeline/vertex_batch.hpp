#pragma once
// Vertices of one glBegin/glEnd (or one array draw) in structure-of-arrays
// form. The batch is owned by the context and reused: clear() keeps capacity,
// so steady-state drawing allocates nothing.
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace softgl::pipeline {

constexpr int kMaxTextureUnits = 4;

struct Material {
  glm::vec4 ambient{0.2f, 0.2f, 0.2f, 1.0f};
  glm::vec4 diffuse{0.8f, 0.8f, 0.8f, 1.0f};
  glm::vec4 specular{0.0f, 0.0f, 0.0f, 1.0f};
  glm::vec4 emission{0.0f, 0.0f, 0.0f, 1.0f};
  float shininess = 0.0f;
};

// Vertices per batch before a glBegin/glEnd is drawn in pieces: memory stays
// bounded however many vertices a program submits.
constexpr uint32_t kBatchFlushVertices = 4096;

struct BatchContinuation {
  bool strip = false;     // a line strip's or loop's first segment keeps the stipple counter
  bool loopHead = false;  // vertex 0 is a line loop's first vertex: it only closes the loop
  bool open = false;      // more batches follow: a line loop is not closed yet
};

struct VertexBatch {
  std::vector<glm::vec4> position;        // object coordinates
  std::vector<glm::vec4> color;           // current colour at the vertex
  std::vector<glm::vec3> normal;          // current normal at the vertex
  std::vector<glm::vec3> secondaryColor;  // current secondary colour (GL 1.4) at the vertex
  std::vector<float> fogCoord;            // current fog coordinate (GL 1.4) at the vertex
  std::array<std::vector<glm::vec4>, kMaxTextureUnits> texcoord;  // texcoordUnits' only
  std::vector<uint8_t> edgeFlag;

  // The units whose current texture coordinates each vertex records: the
  // live units that read them, fixed at glBegin from the validated plan.
  uint8_t texcoordUnits = 0;
  // glMaterial between Begin and End: materialIndex[i] selects the
  // front/back material pair in materials (index 0 = the plan's own).
  std::vector<uint32_t> materialIndex;
  std::vector<std::array<Material, 2>> materials;

  // How this batch continues a primitive begun in an earlier batch (a long
  // glBegin/glEnd or an evaluator mesh drawn in bounded batches).
  BatchContinuation continuation;
  // A glBegin/glEnd is drawn and restarted every `flushVertices` vertices
  // (state/vertex/immediate_input.cpp); kept by clear(), so that tests can lower it.
  uint32_t flushVertices = kBatchFlushVertices;

  std::size_t size() const { return position.size(); }
  void clear();
  // Keeps only the vertices idx[0..count) (ascending), moved to the front
  // with their attributes and materials; the materials no kept vertex uses,
  // except the one later vertices take, are dropped.
  void keepOnly(const uint32_t* idx, std::size_t count);
};

}  // namespace softgl::pipeline
