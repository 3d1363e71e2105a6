#include "pipeline/lighting.hpp"

#include <cmath>

namespace softgl::pipeline {

namespace {

bool finite3(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// Unit vector, or 0 for a zero-length or non-finite input.
glm::vec3 safeNormalize(const glm::vec3& v) {
  const float len = glm::length(v);
  if (!(len > 0.0f) || !std::isfinite(len)) return glm::vec3(0.0f);
  return v / len;
}

bool colorMaterialApplies(const VertexPlan& plan, int face) {
  if (!plan.colorMaterial) return false;
  return plan.colorMaterialFace == Face::FrontAndBack ||
         (plan.colorMaterialFace == Face::Front) == (face == 0);
}

const Material& vertexMaterial(const VertexPlan& plan, const VertexBatch& batch, std::size_t i,
                               int face) {
  // materialIndex[i] selects batch.materials[k]; materials[0] is the plan's own
  // (see vertex_batch.hpp). Out-of-range indices fall back to the plan's.
  if (i < batch.materialIndex.size()) {
    const std::size_t k = batch.materialIndex[i];
    if (k < batch.materials.size()) return batch.materials[k][std::size_t(face)];
  }
  return plan.material[std::size_t(face)];
}

// Per-vertex materials: glMaterial inside Begin/End and glColorMaterial.
void fillMaterials(const VertexPlan& plan, const VertexBatch& batch, int face, LightingScratch& s) {
  const std::size_t n = batch.size();
  s.ambient.resize(n);
  s.diffuse.resize(n);
  s.specular.resize(n);
  s.emission.resize(n);
  s.shininess.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Material& m = vertexMaterial(plan, batch, i, face);
    s.ambient[i] = m.ambient;
    s.diffuse[i] = m.diffuse;
    s.specular[i] = m.specular;
    s.emission[i] = m.emission;
    s.shininess[i] = m.shininess;
  }
  if (!colorMaterialApplies(plan, face) || batch.color.size() != n) return;
  for (std::size_t i = 0; i < n; ++i) {
    const glm::vec4 c = batch.color[i];
    switch (plan.colorMaterialMode) {
      case ColorMaterialMode::Ambient:
        s.ambient[i] = c;
        break;
      case ColorMaterialMode::Diffuse:
        s.diffuse[i] = c;
        break;
      case ColorMaterialMode::Specular:
        s.specular[i] = c;
        break;
      case ColorMaterialMode::Emission:
        s.emission[i] = c;
        break;
      case ColorMaterialMode::AmbientAndDiffuse:
        s.ambient[i] = s.diffuse[i] = c;
        break;
    }
  }
}

// Light-dependent values that are the same for every vertex.
struct LightSetup {
  bool local, spot;
  glm::vec3 position;   // local light: P/w
  glm::vec3 direction;  // infinite light: unit vector towards the light
  glm::vec3 spotDir;    // unit spot direction
  float spotExponent, spotCos;
  float k0, k1, k2;
};

LightSetup setupLight(const LightPlan& l) {
  LightSetup s{};
  s.local = l.positionEye.w != 0.0f;
  if (s.local)
    s.position = glm::vec3(l.positionEye) / l.positionEye.w;
  else
    s.direction = safeNormalize(glm::vec3(l.positionEye));
  s.spot = l.spotCutoffDeg != 180.0f;
  s.spotDir = safeNormalize(l.spotDirectionEye);
  s.spotExponent = l.spotExponent;
  s.spotCos = l.spotCosCutoff;
  s.k0 = l.constantAttenuation;
  s.k1 = l.linearAttenuation;
  s.k2 = l.quadraticAttenuation;
  return s;
}

// Accumulates one light's ambient + diffuse (accum) and specular (spec) terms
// for one face. kUniform: one material for the whole batch (products with
// the light colours precomputed); else per-vertex materials from scratch.
template <bool kUniform>
void accumulateLight(const VertexPlan& plan, const LightPlan& light, const Material& mat,
                     float normalSign, std::size_t n, LightingScratch& s) {
  const LightSetup ls = setupLight(light);
  const glm::vec3 la(light.ambient), ld(light.diffuse), lsp(light.specular);
  const glm::vec3 ambProd = glm::vec3(mat.ambient) * la;
  const glm::vec3 difProd = glm::vec3(mat.diffuse) * ld;
  const glm::vec3 specProd = glm::vec3(mat.specular) * lsp;
  const glm::vec3 viewInf(0.0f, 0.0f, 1.0f);
  // Infinite light and infinite viewer: the half vector is the same everywhere.
  const bool constantHalf = !ls.local && !plan.localViewer;
  const glm::vec3 halfInf = safeNormalize(ls.direction + viewInf);
  for (std::size_t i = 0; i < n; ++i) {
    const glm::vec3 nrm = normalSign * s.normal[i];
    glm::vec3 vp;  // unit vector from the vertex to the light
    float att = 1.0f;
    if (ls.local) {
      const glm::vec3 d = ls.position - s.eyePos[i];
      const float dist = glm::length(d);
      vp = dist > 0.0f ? d / dist : glm::vec3(0.0f);
      att = 1.0f / (ls.k0 + dist * (ls.k1 + dist * ls.k2));
    } else {
      vp = ls.direction;
    }
    if (ls.spot) {
      const float sd = -glm::dot(vp, ls.spotDir);
      att *= sd >= ls.spotCos ? std::pow(sd > 0.0f ? sd : 0.0f, ls.spotExponent) : 0.0f;
    }
    const glm::vec3 amb = kUniform ? ambProd : glm::vec3(s.ambient[i]) * la;
    glm::vec3 term = amb;
    const float nDotL = glm::dot(nrm, vp);
    if (nDotL > 0.0f) {
      term += nDotL * (kUniform ? difProd : glm::vec3(s.diffuse[i]) * ld);
      glm::vec3 h = halfInf;
      if (!constantHalf)
        h = safeNormalize(vp + (plan.localViewer ? safeNormalize(-s.eyePos[i]) : viewInf));
      const float nDotH = glm::dot(nrm, h);
      if (nDotH > 0.0f) {
        const float shin = kUniform ? mat.shininess : s.shininess[i];
        s.spec[i] +=
            (att * std::pow(nDotH, shin)) * (kUniform ? specProd : glm::vec3(s.specular[i]) * lsp);
      }
    }
    s.accum[i] += att * term;
  }
}

template <bool kUniform>
void lightFace(const VertexPlan& plan, const Material& mat, int face, std::size_t n,
               LightingScratch& s, LitColors& out) {
  const glm::vec3 sceneAmbient(plan.lightModelAmbient);
  s.accum.resize(n);
  s.spec.assign(n, glm::vec3(0.0f));
  for (std::size_t i = 0; i < n; ++i) {
    const glm::vec4 e = kUniform ? mat.emission : s.emission[i];
    const glm::vec4 a = kUniform ? mat.ambient : s.ambient[i];
    s.accum[i] = glm::vec3(e) + glm::vec3(a) * sceneAmbient;
  }
  const float sign = face == 0 ? 1.0f : -1.0f;
  for (int l = 0; l < plan.numLights; ++l)
    accumulateLight<kUniform>(plan, plan.lights[std::size_t(l)], mat, sign, n, s);

  auto& color = out.color[face];
  auto& secondary = out.secondary[face];
  color.resize(n);
  secondary.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    glm::vec3 c = s.accum[i];
    glm::vec3 sec(0.0f);
    if (plan.separateSpecular)
      sec = s.spec[i];
    else
      c += s.spec[i];
    const float alpha = kUniform ? mat.diffuse.a : s.diffuse[i].a;
    color[i] = glm::vec4(clampColor(c.r), clampColor(c.g), clampColor(c.b), clampColor(alpha));
    secondary[i] = glm::vec3(clampColor(sec.r), clampColor(sec.g), clampColor(sec.b));
  }
}

}  // namespace

void transformNormals(const VertexPlan& plan, const VertexBatch& batch,
                      std::vector<glm::vec3>& out) {
  const std::size_t n = batch.size();
  out.resize(n);
  const bool haveNormals = batch.normal.size() == n;
  const glm::mat3 m = plan.normalMatrix;
  for (std::size_t i = 0; i < n; ++i)
    out[i] = m * (haveNormals ? batch.normal[i] : glm::vec3(0.0f, 0.0f, 1.0f));
  if (plan.normalMode == NormalMode::Rescale) {
    for (std::size_t i = 0; i < n; ++i) out[i] *= plan.rescaleFactor;
  } else if (plan.normalMode == NormalMode::Normalize) {
    for (std::size_t i = 0; i < n; ++i) out[i] = safeNormalize(out[i]);
  }
  // A singular modelview gives inf/nan normals: light them as zero normals.
  for (std::size_t i = 0; i < n; ++i)
    if (!finite3(out[i])) out[i] = glm::vec3(0.0f);
}

void lightVertices(const VertexPlan& plan, const VertexBatch& batch,
                   const std::vector<glm::dvec4>& eye, LightingScratch& s, LitColors& out) {
  const std::size_t n = batch.size();
  transformNormals(plan, batch, s.normal);
  s.eyePos.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const glm::dvec4& e = eye[i];
    const glm::vec3 p = e.w != 0.0 ? glm::vec3(glm::dvec3(e) / e.w) : glm::vec3(glm::dvec3(e));
    s.eyePos[i] = finite3(p) ? p : glm::vec3(0.0f);
  }
  const int faces = plan.twoSide ? 2 : 1;
  for (int f = 0; f < faces; ++f) {
    const bool uniform = batch.materialIndex.empty() && !colorMaterialApplies(plan, f);
    const Material& mat = plan.material[std::size_t(f)];
    if (uniform) {
      lightFace<true>(plan, mat, f, n, s, out);
    } else {
      fillMaterials(plan, batch, f, s);
      lightFace<false>(plan, mat, f, n, s, out);
    }
  }
}

}  // namespace softgl::pipeline
