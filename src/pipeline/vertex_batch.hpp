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

  // A line strip continued from the previous batch (evaluator meshes drawn
  // in bounded batches): its first segment keeps the stipple counter.
  bool continuesStrip = false;

  std::size_t size() const { return position.size(); }
  void clear();
};

}  // namespace softgl::pipeline
