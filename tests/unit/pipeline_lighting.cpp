// Lighting against closed-form values of the GL 1.5 §2.14 equations, one term
// at a time.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "pipeline/lighting.hpp"
#include "pipeline_test_support.hpp"

namespace softgl::pipeline {
namespace {

constexpr float kEps = 1e-5f;
const float kPi = std::acos(-1.0f);
float rad(float deg) {
  return deg * kPi / 180.0f;
}

// A plan with every ambient and emission term zero, one white light, and a
// black material: each test turns on the term it checks.
VertexPlan darkPlan() {
  VertexPlan p = test::basicPlan();
  p.lighting = true;
  p.numLights = 1;
  p.lightModelAmbient = glm::vec4(0, 0, 0, 1);
  LightPlan& l = p.lights[0];
  l.ambient = glm::vec4(0, 0, 0, 1);
  l.diffuse = glm::vec4(0, 0, 0, 1);
  l.specular = glm::vec4(0, 0, 0, 1);
  l.positionEye = glm::vec4(0, 0, 1, 0);
  l.spotDirectionEye = glm::vec3(0, 0, -1);
  for (Material& m : p.material) {
    m.ambient = glm::vec4(0, 0, 0, 1);
    m.diffuse = glm::vec4(0, 0, 0, 1);
    m.specular = glm::vec4(0, 0, 0, 1);
    m.emission = glm::vec4(0, 0, 0, 1);
  }
  return p;
}

struct Lit {
  VertexBatch batch;
  std::vector<glm::dvec4> eye;
  LightingScratch scratch;
  LitColors out;
  void add(glm::vec3 pos, glm::vec3 normal, glm::vec4 color = glm::vec4(1.0f)) {
    test::addVertex(batch, glm::vec4(pos, 1.0f), color, normal);
    eye.emplace_back(glm::dvec3(pos), 1.0);
  }
  // Lights in float, and checks that the double path (VertexPrecision::Double)
  // agrees to float precision.
  void run(const VertexPlan& p) {
    VertexPlan d = p;
    d.precision = VertexPrecision::Double;
    LitColors ref;
    lightVertices(d, batch, eye, scratch, ref);
    lightVertices(p, batch, eye, scratch, out);
    for (int f = 0; f < (p.twoSide ? 2 : 1); ++f) {
      for (std::size_t i = 0; i < batch.size(); ++i) {
        const LitColor &a = out.face[f][i], &b = ref.face[f][i];
        for (int k = 0; k < 4; ++k) EXPECT_NEAR(a.primary[k], b.primary[k], 1e-5f);
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(a.secondary[k], b.secondary[k], 1e-5f);
      }
    }
  }
  glm::vec4 front(std::size_t i = 0) const { return out.face[0][i].primary; }
  glm::vec4 back(std::size_t i = 0) const { return out.face[1][i].primary; }
};

void expectColor(glm::vec4 c, float r, float g, float b, float a) {
  EXPECT_NEAR(c.r, r, kEps);
  EXPECT_NEAR(c.g, g, kEps);
  EXPECT_NEAR(c.b, b, kEps);
  EXPECT_NEAR(c.a, a, kEps);
}

TEST(PipelineLighting, DiffuseDirectionalIsMaterialTimesCosine) {
  VertexPlan p = darkPlan();
  p.lights[0].diffuse = glm::vec4(1, 1, 1, 1);
  p.material[0].diffuse = glm::vec4(0.8f, 0.6f, 0.4f, 0.7f);
  Lit lit;
  lit.add({0, 0, 0}, {0, std::sin(rad(60)), std::cos(rad(60))});
  lit.add({0, 0, 0}, {0, 0, -1});  // facing away: no diffuse
  lit.run(p);
  expectColor(lit.front(0), 0.4f, 0.3f, 0.2f, 0.7f);
  expectColor(lit.front(1), 0, 0, 0, 0.7f);
}

TEST(PipelineLighting, SpecularFollowsShininess) {
  VertexPlan p = darkPlan();
  p.lights[0].specular = glm::vec4(1, 1, 1, 1);
  p.material[0].specular = glm::vec4(1, 0.5f, 0.25f, 1);
  p.material[0].shininess = 10;
  Lit lit;
  // Light and (infinite) viewer both along +z: h = +z, n.h = cos 30.
  lit.add({0, 0, 0}, {std::sin(rad(30)), 0, std::cos(rad(30))});
  lit.run(p);
  const float s = std::pow(std::cos(rad(30)), 10.0f);
  expectColor(lit.front(), s, 0.5f * s, 0.25f * s, 1);
}

TEST(PipelineLighting, LocalLightAttenuation) {
  VertexPlan p = darkPlan();
  LightPlan& l = p.lights[0];
  l.positionEye = glm::vec4(0, 0, 5, 1);
  l.diffuse = glm::vec4(1, 1, 1, 1);
  l.ambient = glm::vec4(0.5f, 0.5f, 0.5f, 1);
  l.constantAttenuation = 1;
  l.linearAttenuation = 0.5f;
  l.quadraticAttenuation = 0.25f;
  p.material[0].diffuse = glm::vec4(1, 1, 1, 1);
  p.material[0].ambient = glm::vec4(1, 1, 1, 1);
  Lit lit;
  lit.add({0, 0, 0}, {0, 0, 1});
  lit.run(p);
  const float att = 1.0f / (1.0f + 0.5f * 5.0f + 0.25f * 25.0f);
  const float v = att * (0.5f + 1.0f);
  expectColor(lit.front(), v, v, v, 1);
}

TEST(PipelineLighting, InfiniteLightIsNotAttenuated) {
  VertexPlan p = darkPlan();
  p.lights[0].diffuse = glm::vec4(1, 1, 1, 1);
  p.lights[0].constantAttenuation = 4;
  p.material[0].diffuse = glm::vec4(0.5f, 0.5f, 0.5f, 1);
  Lit lit;
  lit.add({0, 0, 0}, {0, 0, 1});
  lit.run(p);
  expectColor(lit.front(), 0.5f, 0.5f, 0.5f, 1);
}

TEST(PipelineLighting, SpotConeEdgeAndExponent) {
  VertexPlan p = darkPlan();
  LightPlan& l = p.lights[0];
  l.positionEye = glm::vec4(0, 0, 1, 1);
  l.spotDirectionEye = glm::vec3(0, 0, -2);  // not unit: GL normalizes it
  l.spotCutoffDeg = 30;
  l.spotCosCutoff = std::cos(rad(30));
  l.spotExponent = 2;
  l.diffuse = glm::vec4(1, 1, 1, 1);
  p.material[0].diffuse = glm::vec4(1, 1, 1, 1);
  Lit lit;
  lit.add({std::tan(rad(29)), 0, 0}, {0, 0, 1});  // just inside the cone
  lit.add({std::tan(rad(31)), 0, 0}, {0, 0, 1});  // just outside
  lit.run(p);
  const float c = std::cos(rad(29));
  // spot factor cos^2, diffuse n.L = cos, attenuation 1.
  const float v = c * c * c;
  expectColor(lit.front(0), v, v, v, 1);
  expectColor(lit.front(1), 0, 0, 0, 1);
}

TEST(PipelineLighting, SpotExponent128StaysFinite) {
  VertexPlan p = darkPlan();
  LightPlan& l = p.lights[0];
  l.positionEye = glm::vec4(0, 0, 1, 1);
  l.spotCutoffDeg = 90;
  l.spotCosCutoff = 0;
  l.spotExponent = 128;
  l.diffuse = glm::vec4(1, 1, 1, 1);
  p.material[0].diffuse = glm::vec4(1, 1, 1, 1);
  Lit lit;
  lit.add({0, 0, 0}, {0, 0, 1});    // on the axis: factor 1
  lit.add({100, 0, 0}, {0, 0, 1});  // far off axis: underflows to 0
  lit.run(p);
  expectColor(lit.front(0), 1, 1, 1, 1);
  EXPECT_TRUE(std::isfinite(lit.front(1).r));
  EXPECT_NEAR(lit.front(1).r, 0.0f, kEps);
}

TEST(PipelineLighting, LocalViewerChangesTheHalfVector) {
  VertexPlan p = darkPlan();
  p.lights[0].specular = glm::vec4(1, 1, 1, 1);
  p.material[0].specular = glm::vec4(1, 1, 1, 1);
  p.material[0].shininess = 4;
  Lit lit;
  lit.add({1, 0, -1}, {0, 0, 1});
  lit.run(p);
  expectColor(lit.front(), 1, 1, 1, 1);  // viewer along +z: h = n
  p.localViewer = true;
  lit.run(p);
  // V = normalize(-P) = (-1,0,1)/sqrt2, L = +z: the angle of h to n is 22.5 deg.
  const float s = std::pow(std::cos(rad(22.5f)), 4.0f);
  expectColor(lit.front(), s, s, s, 1);
}

TEST(PipelineLighting, TwoSidedBackUsesBackMaterialAndNegatedNormal) {
  VertexPlan p = darkPlan();
  p.twoSide = true;
  p.lights[0].positionEye = glm::vec4(0, 0, -1, 0);  // behind the surface
  p.lights[0].diffuse = glm::vec4(1, 1, 1, 1);
  p.material[0].diffuse = glm::vec4(1, 0, 0, 1);
  p.material[1].diffuse = glm::vec4(0, 1, 0, 0.5f);
  Lit lit;
  lit.add({0, 0, 0}, {0, 0, 1});
  lit.run(p);
  expectColor(lit.front(), 0, 0, 0, 1);
  expectColor(lit.back(), 0, 1, 0, 0.5f);
}

TEST(PipelineLighting, LightModelAmbientAndEmission) {
  VertexPlan p = darkPlan();
  p.lightModelAmbient = glm::vec4(0.2f, 0.4f, 0.6f, 1);
  p.material[0].ambient = glm::vec4(0.5f, 0.5f, 0.5f, 1);
  p.material[0].emission = glm::vec4(0.1f, 0.0f, 0.2f, 1);
  Lit lit;
  lit.add({0, 0, 0}, {0, 0, 1});
  lit.run(p);
  expectColor(lit.front(), 0.1f + 0.1f, 0.2f, 0.2f + 0.3f, 1);
}

TEST(PipelineLighting, ColorMaterialModes) {
  const glm::vec4 color(1, 0.5f, 0.25f, 0.5f);
  VertexPlan p = darkPlan();
  p.colorMaterial = true;
  p.lightModelAmbient = glm::vec4(0.5f, 0.5f, 0.5f, 1);
  p.lights[0].diffuse = glm::vec4(1, 1, 1, 1);
  p.lights[0].specular = glm::vec4(1, 1, 1, 1);
  Lit lit;
  lit.add({0, 0, 0}, {0, 0, 1}, color);

  p.colorMaterialMode = ColorMaterialMode::Diffuse;
  lit.run(p);
  expectColor(lit.front(), 1, 0.5f, 0.25f, 0.5f);
  p.colorMaterialMode = ColorMaterialMode::Ambient;
  lit.run(p);
  expectColor(lit.front(), 0.5f, 0.25f, 0.125f, 1);  // alpha stays the diffuse alpha
  p.colorMaterialMode = ColorMaterialMode::Emission;
  lit.run(p);
  expectColor(lit.front(), 1, 0.5f, 0.25f, 1);
  p.colorMaterialMode = ColorMaterialMode::Specular;  // n = h = L: factor 1
  lit.run(p);
  expectColor(lit.front(), 1, 0.5f, 0.25f, 1);
  p.colorMaterialMode = ColorMaterialMode::AmbientAndDiffuse;
  lit.run(p);
  expectColor(lit.front(), 1, 0.75f, 0.375f, 0.5f);
}

TEST(PipelineLighting, ColorMaterialOnBackFaceLeavesFront) {
  VertexPlan p = darkPlan();
  p.twoSide = true;
  p.colorMaterial = true;
  p.colorMaterialFace = Face::Back;
  p.colorMaterialMode = ColorMaterialMode::Emission;
  p.material[0].emission = glm::vec4(0, 0, 1, 1);
  Lit lit;
  lit.add({0, 0, 0}, {0, 0, 1}, glm::vec4(1, 0, 0, 1));
  lit.run(p);
  expectColor(lit.front(), 0, 0, 1, 1);
  expectColor(lit.back(), 1, 0, 0, 1);
}

TEST(PipelineLighting, SeparateSpecularGoesToSecondary) {
  VertexPlan p = darkPlan();
  p.lights[0].diffuse = glm::vec4(1, 1, 1, 1);
  p.lights[0].specular = glm::vec4(1, 1, 1, 1);
  p.material[0].diffuse = glm::vec4(0.25f, 0.25f, 0.25f, 1);
  p.material[0].specular = glm::vec4(0.5f, 0.5f, 0.5f, 1);
  Lit lit;
  lit.add({0, 0, 0}, {0, 0, 1});
  lit.run(p);
  expectColor(lit.front(), 0.75f, 0.75f, 0.75f, 1);
  EXPECT_NEAR(lit.out.face[0][0].secondary.r, 0.0f, kEps);
  p.separateSpecular = true;
  lit.run(p);
  expectColor(lit.front(), 0.25f, 0.25f, 0.25f, 1);
  EXPECT_NEAR(lit.out.face[0][0].secondary.r, 0.5f, kEps);
  EXPECT_NEAR(lit.out.face[0][0].secondary.b, 0.5f, kEps);
}

TEST(PipelineLighting, NormalizeAndRescaleUndoAScaledModelview) {
  VertexPlan p = darkPlan();
  p.lights[0].diffuse = glm::vec4(1, 1, 1, 1);
  p.material[0].diffuse = glm::vec4(0.8f, 0.8f, 0.8f, 1);
  // glScale(2): the normal matrix (inverse transpose) halves normals.
  p.normalMatrix = glm::mat3(0.5f);
  Lit lit;
  lit.add({0, 0, 0}, {0, 0, 1});
  lit.run(p);
  expectColor(lit.front(), 0.4f, 0.4f, 0.4f, 1);
  p.normalMode = NormalMode::Normalize;
  lit.run(p);
  expectColor(lit.front(), 0.8f, 0.8f, 0.8f, 1);
  p.normalMode = NormalMode::Rescale;
  p.rescaleFactor = 2;
  lit.run(p);
  expectColor(lit.front(), 0.8f, 0.8f, 0.8f, 1);
}

TEST(PipelineLighting, MaterialChangesInsideBeginEnd) {
  VertexPlan p = darkPlan();
  p.lights[0].diffuse = glm::vec4(1, 1, 1, 1);
  p.material[0].diffuse = glm::vec4(1, 0, 0, 1);
  Lit lit;
  lit.add({0, 0, 0}, {0, 0, 1});
  lit.add({0, 0, 0}, {0, 0, 1});
  lit.batch.materials.push_back(p.material);
  lit.batch.materials.push_back(p.material);
  lit.batch.materials[1][0].diffuse = glm::vec4(0, 1, 0, 1);
  lit.batch.materialIndex = {0, 1};
  lit.run(p);
  expectColor(lit.front(0), 1, 0, 0, 1);
  expectColor(lit.front(1), 0, 1, 0, 1);
}

TEST(PipelineLighting, DegenerateInputGivesFiniteColors) {
  VertexPlan p = darkPlan();
  p.numLights = 2;
  p.lights[1] = p.lights[0];
  p.lights[0].diffuse = glm::vec4(1, 1, 1, 1);
  p.lights[1].positionEye = glm::vec4(0, 0, 0, 1);  // at the vertex: zero distance
  p.lights[1].constantAttenuation = 0;              // 1/0 attenuation
  p.lights[1].diffuse = glm::vec4(1, 1, 1, 1);
  p.lights[1].specular = glm::vec4(1, 1, 1, 1);
  p.material[0].diffuse = glm::vec4(1, 1, 1, 1);
  p.material[0].specular = glm::vec4(1, 1, 1, 1);
  p.normalMode = NormalMode::Normalize;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  Lit lit;
  lit.add({0, 0, 0}, {0, 0, 0});  // zero-length normal
  lit.add({1, 0, 0}, {0, 0, 1});
  lit.run(p);
  for (std::size_t i = 0; i < 2; ++i)
    for (int k = 0; k < 4; ++k) EXPECT_TRUE(std::isfinite(lit.front(i)[k]));
  // A singular modelview: the normal matrix holds inf and nan.
  p.normalMatrix = glm::mat3(nan);
  p.normalMatrix[0][0] = inf;
  lit.eye[1] = glm::dvec4(nan, 0, 0, 1);
  lit.run(p);
  for (std::size_t i = 0; i < 2; ++i)
    for (int k = 0; k < 4; ++k) {
      EXPECT_TRUE(std::isfinite(lit.front(i)[k]));
      EXPECT_GE(lit.front(i)[k], 0.0f);
      EXPECT_LE(lit.front(i)[k], 1.0f);
    }
}

TEST(PipelineLighting, ColorsClampToOne) {
  VertexPlan p = darkPlan();
  p.material[0].emission = glm::vec4(3, -1, 0.5f, 1);
  p.material[0].diffuse = glm::vec4(0, 0, 0, 2);
  Lit lit;
  lit.add({0, 0, 0}, {0, 0, 1});
  lit.run(p);
  expectColor(lit.front(), 1, 0, 0.5f, 1);
}

TEST(PipelineLighting, EightLightsAddUp) {
  VertexPlan p = darkPlan();
  p.numLights = 8;
  for (auto& l : p.lights) {
    l = p.lights[0];
    l.diffuse = glm::vec4(0.1f, 0.1f, 0.1f, 1);
  }
  p.material[0].diffuse = glm::vec4(1, 1, 1, 1);
  Lit lit;
  lit.add({0, 0, 0}, {0, 0, 1});
  lit.run(p);
  expectColor(lit.front(), 0.8f, 0.8f, 0.8f, 1);
}

}  // namespace
}  // namespace softgl::pipeline
