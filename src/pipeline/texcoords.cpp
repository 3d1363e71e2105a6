#include "pipeline/texcoords.hpp"

#include <cmath>

#include "pipeline/lighting.hpp"

namespace softgl::pipeline {

namespace {

bool usesReflection(const TexCoordUnitPlan& u) {
  for (int k = 0; k < 4; ++k)
    if ((u.genMask & (1u << k)) && (u.mode[std::size_t(k)] == TexGenMode::SphereMap ||
                                    u.mode[std::size_t(k)] == TexGenMode::ReflectionMap))
      return true;
  return false;
}

// r = u - 2 n' (n' . u), u the unit vector from the eye to the vertex.
void reflections(const std::vector<glm::dvec4>& eye, const SoaArrays<float, 3>& normal,
                 std::vector<glm::vec3>& out) {
  const std::size_t n = eye.size();
  out.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    // As Mesa: the direction of (xe, ye, ze), w not divided out.
    const glm::dvec3 e(eye[i]);
    const double len = glm::length(e);
    const glm::vec3 u = len > 0.0 && std::isfinite(len) ? glm::vec3(e / len) : glm::vec3(0.0f);
    const glm::vec3 nn(normal[0][i], normal[1][i], normal[2][i]);
    out[i] = u - 2.0f * nn * glm::dot(nn, u);
  }
}

void generate(const TexCoordUnitPlan& up, int k, const VertexBatch& batch,
              const std::vector<glm::dvec4>& eye, const TexCoordScratch& s,
              std::vector<glm::vec4>& coord) {
  const std::size_t n = coord.size();
  const glm::dvec4 p = up.plane[std::size_t(k)];
  switch (up.mode[std::size_t(k)]) {
    case TexGenMode::ObjectLinear:
      for (std::size_t i = 0; i < n; ++i)
        coord[i][k] = float(glm::dot(p, glm::dvec4(batch.position[i])));
      break;
    case TexGenMode::EyeLinear:
      for (std::size_t i = 0; i < n; ++i) coord[i][k] = float(glm::dot(p, eye[i]));
      break;
    case TexGenMode::SphereMap:
      for (std::size_t i = 0; i < n; ++i) {
        const glm::vec3& r = s.reflect[i];
        const float m = 2.0f * std::sqrt(r.x * r.x + r.y * r.y + (r.z + 1.0f) * (r.z + 1.0f));
        coord[i][k] = m > 0.0f ? r[k] / m + 0.5f : 0.5f;
      }
      break;
    case TexGenMode::ReflectionMap:
      for (std::size_t i = 0; i < n; ++i) coord[i][k] = s.reflect[i][k];
      break;
    case TexGenMode::NormalMap:
      for (std::size_t i = 0; i < n; ++i) coord[i][k] = s.normal[k][i];
      break;
  }
}

}  // namespace

void selectCoordUnits(TexCoordPlan& tp, uint8_t units) {
  tp.liveUnits = units;
  tp.recordUnits = 0;
  tp.needEye = tp.needNormal = false;
  for (int u = 0; u < kMaxTextureUnits; ++u) {
    if (!(units & (1u << u))) continue;
    const TexCoordUnitPlan& up = tp.units[std::size_t(u)];
    if (up.genMask != 0xF) tp.recordUnits |= uint8_t(1u << u);
    for (std::size_t k = 0; k < 4; ++k) {
      if (!(up.genMask & (1u << k))) continue;
      const TexGenMode m = up.mode[k];
      tp.needEye = tp.needEye || (m != TexGenMode::ObjectLinear && m != TexGenMode::NormalMap);
      tp.needNormal = tp.needNormal || m == TexGenMode::SphereMap ||
                      m == TexGenMode::ReflectionMap || m == TexGenMode::NormalMap;
    }
  }
}

void texCoordVertices(const VertexPlan& plan, const VertexBatch& batch,
                      const std::vector<glm::dvec4>& eye, TexCoordScratch& s, raster::Vertex* win) {
  const TexCoordPlan& tp = plan.texcoord;
  const std::size_t n = batch.size();
  if (tp.needNormal) transformNormals(plan, batch, s.normal);
  bool reflectDone = false;
  s.coord.resize(n);
  for (int u = 0; u < kMaxTextureUnits; ++u) {
    if (!(tp.liveUnits & (1u << u))) continue;
    const TexCoordUnitPlan& up = tp.units[std::size_t(u)];
    const auto& current = batch.texcoord[std::size_t(u)];
    if ((tp.recordUnits & (1u << u)) && current.size() == n)
      std::copy(current.begin(), current.end(), s.coord.begin());
    else
      std::fill(s.coord.begin(), s.coord.end(), glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    if (!reflectDone && usesReflection(up)) {
      reflections(eye, s.normal, s.reflect);
      reflectDone = true;
    }
    for (int k = 0; k < 4; ++k)
      if (up.genMask & (1u << k)) generate(up, k, batch, eye, s, s.coord);
    if (up.matrix)
      for (glm::vec4& c : s.coord) c = up.textureMatrix * c;
    const std::size_t base = std::size_t(raster::kTexCoord0 + 4 * u);
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t k = 0; k < 4; ++k) win[i].v[base + k] = s.coord[i][int(k)];
  }
}

}  // namespace softgl::pipeline
