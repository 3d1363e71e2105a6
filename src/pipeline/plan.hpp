#pragma once
// The vertex half of the validated plan: everything the transform, lighting,
// clipping and primitive-assembly stages need, resolved from GL state by
// state::validate(). Stages that are off do not appear (numLights == 0 means
// no lighting work, clipPlaneMask == 0 means no user clip tests, ...).
#include <array>
#include <cstdint>

#include <glm/glm.hpp>

#include "pipeline/fog_plan.hpp"
#include "pipeline/texcoord_plan.hpp"
#include "pipeline/vertex_batch.hpp"

namespace softgl::pipeline {

struct LightPlan {
  glm::vec4 ambient, diffuse, specular;
  glm::vec4 positionEye;  // transformed by the modelview at glLight time
  glm::vec3 spotDirectionEye;
  float spotExponent = 0, spotCutoffDeg = 180, spotCosCutoff = -1;
  float constantAttenuation = 1, linearAttenuation = 0, quadraticAttenuation = 0;
};

enum class Face : uint8_t { Front, Back, FrontAndBack };
enum class ColorMaterialMode : uint8_t { Ambient, Diffuse, Specular, Emission, AmbientAndDiffuse };
enum class NormalMode : uint8_t { AsIs, Normalize, Rescale };
enum class PolygonMode : uint8_t { Point, Line, Fill };

// Arithmetic of the transform and lighting stages. Float is the default (clip
// coordinates as Mesa computes them, double where float would overflow);
// Double computes clip coordinates (from these matrices), normals and
// lighting in double.
enum class VertexPrecision : uint8_t { Float, Double };

struct VertexPlan {
  VertexPrecision precision = VertexPrecision::Float;
  glm::mat4 modelview{1.0f};
  glm::mat4 projection{1.0f};
  glm::mat3 normalMatrix{1.0f};  // inverse transpose of the modelview's upper 3x3

  // Lighting (numLights == 0 && !lighting: colours pass through).
  bool lighting = false;
  int numLights = 0;  // enabled lights, compacted in order
  std::array<LightPlan, 8> lights{};
  std::array<Material, 2> material{};  // [0] front, [1] back
  glm::vec4 lightModelAmbient{0.2f, 0.2f, 0.2f, 1.0f};
  bool localViewer = false;
  bool twoSide = false;
  bool separateSpecular = false;
  bool colorMaterial = false;
  Face colorMaterialFace = Face::FrontAndBack;
  ColorMaterialMode colorMaterialMode = ColorMaterialMode::AmbientAndDiffuse;
  NormalMode normalMode = NormalMode::AsIs;
  float rescaleFactor = 1.0f;  // for NormalMode::Rescale

  // User clip planes in eye coordinates (transformed at glClipPlane time).
  uint8_t clipPlaneMask = 0;
  std::array<glm::vec4, 6> clipPlanes{};

  // Primitive assembly and facing.
  bool flatShade = false;
  bool cullEnabled = false;
  Face cullFace = Face::Back;
  bool frontFaceCCW = true;
  PolygonMode polygonModeFront = PolygonMode::Fill;
  PolygonMode polygonModeBack = PolygonMode::Fill;
  bool offsetPoint = false, offsetLine = false, offsetFill = false;
  float offsetFactor = 0, offsetUnits = 0;
  int depthBits = 24;  // resolution r = 1 / 2^depthBits for polygon offset units

  TexCoordPlan texcoord;  // texgen and texture matrices of the live units (issue 4)
  FogPlan fog;            // fog coordinate source and per-vertex fog (issue 5)
  // Point size distance attenuation (GL 1.4 point parameters): the derived size
  // size * sqrt(1 / (a + b d + c d^2)), d the eye distance, clamped to
  // [pointSizeMin, pointSizeMax], goes into raster::Vertex::pointSize.
  bool pointAttenuation = false;
  glm::vec3 pointDistanceAttenuation{1, 0, 0};
  float pointSize = 1, pointSizeMin = 1, pointSizeMax = 64;

  // Viewport and depth range.
  int viewportX = 0, viewportY = 0, viewportW = 0, viewportH = 0;
  double depthNear = 0.0, depthFar = 1.0;
};

}  // namespace softgl::pipeline
