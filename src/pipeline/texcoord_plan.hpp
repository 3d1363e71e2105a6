#pragma once
// Per-unit texture coordinate generation and texture matrices for the vertex
// stage (GL 1.5 §2.11.4, §2.10.2). Validate fills `units` for every unit;
// selectCoordUnits (pipeline/texcoords.hpp) then marks the units a consumer
// reads (the sampled units for primitives, unit 0 too in GL_FEEDBACK, every
// unit for the raster position), and only those are computed. A unit's
// identity matrix and ungenerated coordinates cost nothing.
#include <array>
#include <cstdint>

#include <glm/glm.hpp>

namespace softgl::pipeline {

enum class TexGenMode : uint8_t { ObjectLinear, EyeLinear, SphereMap, ReflectionMap, NormalMap };

struct TexCoordUnitPlan {
  uint8_t genMask = 0;  // bit k: coordinate k (S, T, R, Q) is generated
  std::array<TexGenMode, 4> mode{};
  std::array<glm::dvec4, 4> plane{};  // object plane, or eye plane for EyeLinear
  bool matrix = false;                // the texture matrix is not the identity
  glm::mat4 textureMatrix{1.0f};
};

struct TexCoordPlan {
  uint8_t liveUnits = 0;    // units whose coordinates are computed (selectCoordUnits)
  uint8_t recordUnits = 0;  // of those, units that read the current coordinates (not all generated)
  bool needEye = false;     // EYE_LINEAR, SPHERE_MAP or REFLECTION_MAP on one of them
  bool needNormal = false;  // SPHERE_MAP, REFLECTION_MAP or NORMAL_MAP on one of them
  std::array<TexCoordUnitPlan, 4> units{};
};

}  // namespace softgl::pipeline
