#include "pipeline/lighting.hpp"

#include <array>
#include <cmath>
#include <cstddef>
#include <type_traits>
#include <utility>

#include "pipeline/lanes.hpp"

// Lanes of four doubles pass by value between the internal functions below
// (see lanes.hpp).
#pragma GCC diagnostic ignored "-Wpsabi"

namespace softgl::pipeline {

namespace {

template <class T>
using Vec3 = glm::vec<3, T, glm::defaultp>;

// Three components of four vertices.
template <class T>
struct Lanes3 {
  V4<T> x, y, z;
};

template <class T>
Lanes3<T> splat3(const Vec3<T>& v) {
  return {splat4(v.x), splat4(v.y), splat4(v.z)};
}

template <class T>
Lanes3<T> load3(const SoaArrays<T, 3>& a, std::size_t i) {
  return {load4(a[0] + i), load4(a[1] + i), load4(a[2] + i)};
}

template <class T>
void store3(SoaArrays<T, 3>& a, std::size_t i, const Lanes3<T>& v) {
  store4(a[0] + i, v.x);
  store4(a[1] + i, v.y);
  store4(a[2] + i, v.z);
}

// Sums grouped as glm::dot groups them.
template <class T>
V4<T> dot3(const Lanes3<T>& a, const Lanes3<T>& b) {
  return (a.x * b.x + a.y * b.y) + a.z * b.z;
}

// Unit vector, or 0 for a zero-length or non-finite input.
template <class T>
Vec3<T> safeNormalize(const Vec3<T>& v) {
  const T len = glm::length(v);
  if (!(len > T(0)) || !std::isfinite(len)) return Vec3<T>(T(0));
  return v / len;
}

template <class T>
Lanes3<T> safeNormalize(const Lanes3<T>& v) {
  const V4<T> len = sqrt4(dot3(v, v));
  const auto ok = (len > T(0)) & (len - len == T(0));
  return {ok ? v.x / len : V4<T>{}, ok ? v.y / len : V4<T>{}, ok ? v.z / len : V4<T>{}};
}

template <class T>
void padLanes(T* a, std::size_t n, T value) {
  for (std::size_t i = n; i < roundUpLanes(n); ++i) a[i] = value;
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

template <class T>
void setRgba(SoaArrays<T, 4>& a, std::size_t i, const glm::vec4& c) {
  for (int k = 0; k < 4; ++k) a[k][i] = T(c[k]);
}

// Per-vertex materials: glMaterial inside Begin/End and glColorMaterial.
template <class T>
void fillMaterials(const VertexPlan& plan, const VertexBatch& batch, int face,
                   LightingArrays<T>& s) {
  const std::size_t n = batch.size();
  for (auto* a : {&s.ambient, &s.diffuse, &s.specular, &s.emission}) a->ensure(n);
  s.shininess.ensure(n);
  for (std::size_t i = 0; i < roundUpLanes(n); ++i) {
    const Material& m = i < n ? vertexMaterial(plan, batch, i, face) : plan.material[0];
    setRgba(s.ambient, i, m.ambient);
    setRgba(s.diffuse, i, m.diffuse);
    setRgba(s.specular, i, m.specular);
    setRgba(s.emission, i, m.emission);
    s.shininess[i] = T(m.shininess);
  }
  if (!colorMaterialApplies(plan, face) || batch.color.size() != n) return;
  for (std::size_t i = 0; i < n; ++i) {
    const glm::vec4 c = batch.color[i];
    switch (plan.colorMaterialMode) {
      case ColorMaterialMode::Ambient:
        setRgba(s.ambient, i, c);
        break;
      case ColorMaterialMode::Diffuse:
        setRgba(s.diffuse, i, c);
        break;
      case ColorMaterialMode::Specular:
        setRgba(s.specular, i, c);
        break;
      case ColorMaterialMode::Emission:
        setRgba(s.emission, i, c);
        break;
      case ColorMaterialMode::AmbientAndDiffuse:
        setRgba(s.ambient, i, c);
        setRgba(s.diffuse, i, c);
        break;
    }
  }
}

// Light-dependent values that are the same for every vertex of the batch,
// with the products of the light's colours and the face's own material.
template <class T>
struct LightSetup {
  bool local, spot;
  Vec3<T> position;   // local light: P/w
  Vec3<T> direction;  // infinite light: unit vector towards the light
  Vec3<T> spotDir;    // unit spot direction
  Vec3<T> halfInf;    // infinite light and viewer: the half vector
  T spotExponent, spotCos;
  T k0, k1, k2;
  Vec3<T> la, ld, ls;                  // light colours
  Vec3<T> ambProd, difProd, specProd;  // times the face's material
  T shininess;                         // the face's material
};

template <class T>
LightSetup<T> setupLight(const LightPlan& l, const Material& mat) {
  LightSetup<T> s{};
  s.local = l.positionEye.w != 0.0f;
  const Vec3<T> p(glm::vec3(l.positionEye));
  if (s.local)
    s.position = p / T(l.positionEye.w);
  else
    s.direction = safeNormalize(p);
  s.halfInf = safeNormalize(s.direction + Vec3<T>(0, 0, 1));
  s.spot = l.spotCutoffDeg != 180.0f;
  s.spotDir = safeNormalize(Vec3<T>(l.spotDirectionEye));
  s.spotExponent = T(l.spotExponent);
  s.spotCos = T(l.spotCosCutoff);
  s.k0 = T(l.constantAttenuation);
  s.k1 = T(l.linearAttenuation);
  s.k2 = T(l.quadraticAttenuation);
  s.la = Vec3<T>(glm::vec3(l.ambient));
  s.ld = Vec3<T>(glm::vec3(l.diffuse));
  s.ls = Vec3<T>(glm::vec3(l.specular));
  s.ambProd = Vec3<T>(glm::vec3(mat.ambient)) * s.la;
  s.difProd = Vec3<T>(glm::vec3(mat.diffuse)) * s.ld;
  s.specProd = Vec3<T>(glm::vec3(mat.specular)) * s.ls;
  s.shininess = T(mat.shininess);
  return s;
}

// The kernel's compile-time choices.
enum LightBits : unsigned {
  kLocalBit = 1,          // local light (distance, attenuation)
  kSpotBit = 2,           // spot cone
  kLocalViewerBit = 4,    // GL_LIGHT_MODEL_LOCAL_VIEWER
  kUniformBit = 8,        // one material for the batch (products precomputed)
  kSpecularZeroBit = 16,  // uniform material and light with a zero specular product
};

// Accumulates one light's ambient + diffuse (accum) and specular (spec)
// terms for one face. With a zero specular product (infinite light: the
// attenuation is finite) the specular term only matters where the power can
// overflow, N.H > 1 for a normal longer than 1, whose 0 * inf gives NaN.
template <class T, unsigned kBits>
void accumulateLight(const LightSetup<T>& light, T normalSign, std::size_t n,
                     LightingArrays<T>& s) {
  const LightSetup<T> L = light;  // a local copy: the stores below cannot alias it
  constexpr bool kLocal = kBits & kLocalBit, kSpot = kBits & kSpotBit;
  constexpr bool kLocalViewer = kBits & kLocalViewerBit, kUniform = kBits & kUniformBit;
  constexpr bool kSpecularZero = kBits & kSpecularZeroBit;
  using V = V4<T>;
  for (std::size_t i = 0; i < n; i += kLanes) {
    Lanes3<T> nrm = load3(s.normal, i);
    nrm = {normalSign * nrm.x, normalSign * nrm.y, normalSign * nrm.z};
    Lanes3<T> vp;  // unit vector from the vertex to the light
    V att = splat4(T(1));
    if constexpr (kLocal) {
      const Lanes3<T> e = load3(s.eyePos, i);
      const Lanes3<T> d{L.position.x - e.x, L.position.y - e.y, L.position.z - e.z};
      const V dist = sqrt4(dot3(d, d));
      const auto away = dist > T(0);
      vp = {away ? d.x / dist : V{}, away ? d.y / dist : V{}, away ? d.z / dist : V{}};
      att = T(1) / (L.k0 + dist * (L.k1 + dist * L.k2));
    } else {
      vp = splat3(L.direction);
    }
    if constexpr (kSpot) {
      const V sd = -dot3(vp, splat3(L.spotDir));
      const auto inside = sd >= L.spotCos;
      V f{};
      for (std::size_t k = 0; k < kLanes; ++k)
        if (inside[k]) f[k] = std::pow(sd[k] > T(0) ? sd[k] : T(0), L.spotExponent);
      att *= f;
    }
    Lanes3<T> term;
    Lanes3<T> dif;
    if constexpr (kUniform) {
      term = splat3(L.ambProd);
      dif = splat3(L.difProd);
    } else {
      term = {load4(s.ambient[0] + i) * L.la.x, load4(s.ambient[1] + i) * L.la.y,
              load4(s.ambient[2] + i) * L.la.z};
      dif = {load4(s.diffuse[0] + i) * L.ld.x, load4(s.diffuse[1] + i) * L.ld.y,
             load4(s.diffuse[2] + i) * L.ld.z};
    }
    const V nDotL = dot3(nrm, vp);
    const auto lit = nDotL > T(0);
    term = {lit ? term.x + nDotL * dif.x : term.x, lit ? term.y + nDotL * dif.y : term.y,
            lit ? term.z + nDotL * dif.z : term.z};
    Lanes3<T> h;
    if constexpr (kLocal || kLocalViewer) {
      const Lanes3<T> view = kLocalViewer ? load3(s.toViewer, i) : splat3(Vec3<T>(0, 0, 1));
      h = safeNormalize(Lanes3<T>{vp.x + view.x, vp.y + view.y, vp.z + view.z});
    } else {
      h = splat3(L.halfInf);
    }
    const V nDotH = dot3(nrm, h);
    auto specular = lit & (nDotH > T(0));
    if constexpr (kSpecularZero) specular &= nDotH > T(1);
    if (anyLane(specular)) {
      V f{};
      for (std::size_t k = 0; k < kLanes; ++k)
        if (specular[k])
          f[k] = att[k] * std::pow(nDotH[k], kUniform ? L.shininess : s.shininess[i + k]);
#pragma GCC unroll 3
      for (int c = 0; c < 3; ++c) {
        const V product = kUniform ? splat4(L.specProd[c]) : load4(s.specular[c] + i) * L.ls[c];
        const V sp = load4(s.spec[c] + i);
        store4(s.spec[c] + i, specular ? sp + f * product : sp);
      }
    }
    Lanes3<T> acc = load3(s.accum, i);
    acc = {acc.x + att * term.x, acc.y + att * term.y, acc.z + att * term.z};
    store3(s.accum, i, acc);
  }
}

template <class T>
using LightKernel = void (*)(const LightSetup<T>&, T, std::size_t, LightingArrays<T>&);

template <class T, std::size_t... kBits>
constexpr std::array<LightKernel<T>, sizeof...(kBits)> lightKernels(std::index_sequence<kBits...>) {
  return {&accumulateLight<T, unsigned(kBits)>...};
}

template <class T>
constexpr auto kLightKernels = lightKernels<T>(std::make_index_sequence<32>());

template <class T>
void lightFace(const VertexPlan& plan, const VertexBatch& batch, int face, LightingArrays<T>& s,
               const ColorTarget& out) {
  const std::size_t n = batch.size();
  const Material& mat = plan.material[std::size_t(face)];
  const bool uniform = batch.materialIndex.empty() && !colorMaterialApplies(plan, face);
  if (!uniform) fillMaterials(plan, batch, face, s);
  const Vec3<T> sceneAmbient(glm::vec3(plan.lightModelAmbient));
  s.accum.ensure(n);
  s.spec.ensure(n);
  const Vec3<T> uniformAccum =
      Vec3<T>(glm::vec3(mat.emission)) + Vec3<T>(glm::vec3(mat.ambient)) * sceneAmbient;
  for (int c = 0; c < 3; ++c) {
    T* accum = s.accum[c];
    T* spec = s.spec[c];
    // The specular sums are cleared in the same loops (not as a memset of
    // their own, which costs an instruction per byte under callgrind).
    if (uniform) {
      const V4<T> a = splat4(uniformAccum[c]);
      for (std::size_t i = 0; i < n; i += kLanes) {
        store4(accum + i, a);
        store4(spec + i, V4<T>{});
      }
    } else {
      const T* e = s.emission[c];
      const T* a = s.ambient[c];
      for (std::size_t i = 0; i < n; i += kLanes) {
        store4(accum + i, load4(e + i) + load4(a + i) * sceneAmbient[c]);
        store4(spec + i, V4<T>{});
      }
    }
  }
  const T sign = face == 0 ? T(1) : T(-1);
  for (int l = 0; l < plan.numLights; ++l) {
    const LightSetup<T> L = setupLight<T>(plan.lights[std::size_t(l)], mat);
    unsigned bits = 0;
    if (L.local) bits |= kLocalBit;
    if (L.spot) bits |= kSpotBit;
    if (plan.localViewer) bits |= kLocalViewerBit;
    if (uniform) bits |= kUniformBit;
    if (uniform && !L.local && L.specProd == Vec3<T>(0)) bits |= kSpecularZeroBit;
    kLightKernels<T>[bits](L, sign, n, s);
  }

  // Clamped, converted to float and transposed: one primary and one
  // secondary vector per vertex.
  using F4 = V4<float>;
  const bool separate = plan.separateSpecular;
  const F4 uniformAlpha = splat4(mat.diffuse.a);
  float* const base = out.base;
  const std::size_t stride = out.stride;
  for (std::size_t i = 0; i < n; i += kLanes) {
    F4 primary[4], secondary[4];
#pragma GCC unroll 3
    for (int c = 0; c < 3; ++c) {
      const V4<T> a = load4(s.accum[c] + i), sp = load4(s.spec[c] + i);
      primary[c] = clamp01(__builtin_convertvector(separate ? a : a + sp, F4));
      secondary[c] = separate ? clamp01(__builtin_convertvector(sp, F4)) : F4{};
    }
    primary[3] =
        clamp01(uniform ? uniformAlpha : __builtin_convertvector(load4(s.diffuse[3] + i), F4));
    secondary[3] = F4{};
    F4 p[4], q[4];
    transpose4(primary, p);
    transpose4(secondary, q);
#pragma GCC unroll 4
    for (std::size_t k = 0; k < kLanes; ++k) {
      float* dst = base + (i + k) * stride;
      store4(dst, p[k]);
      store4(dst + 4, q[k]);
    }
  }
}

// Eye positions (P/w) for local lights, and the unit vectors towards a local
// viewer.
template <class T>
void eyePositions(const VertexPlan& plan, const std::vector<glm::dvec4>& eye, std::size_t n,
                  LightingArrays<T>& s) {
  s.eyePos.ensure(n);
  for (std::size_t i = 0; i < n; ++i) {
    const glm::dvec4& e = eye[i];
    const Vec3<T> p = e.w != 0.0 ? Vec3<T>(glm::dvec3(e) / e.w) : Vec3<T>(glm::dvec3(e));
    const bool finite = std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
    for (int c = 0; c < 3; ++c) s.eyePos[c][i] = finite ? p[c] : T(0);
  }
  for (int c = 0; c < 3; ++c) padLanes(s.eyePos[c], n, T(0));
  if (!plan.localViewer) return;
  s.toViewer.ensure(n);
  for (std::size_t i = 0; i < n; i += kLanes) {
    const Lanes3<T> e = load3(s.eyePos, i);
    store3(s.toViewer, i, safeNormalize(Lanes3<T>{-e.x, -e.y, -e.z}));
  }
}

template <class T>
void lightAll(const VertexPlan& plan, const VertexBatch& batch, const std::vector<glm::dvec4>& eye,
              LightingArrays<T>& s, const ColorTarget faces[2]) {
  transformNormals(plan, batch, s.normal);
  if (lightingNeedsEye(plan)) eyePositions(plan, eye, batch.size(), s);
  const int count = plan.twoSide ? 2 : 1;
  for (int f = 0; f < count; ++f) lightFace(plan, batch, f, s, faces[f]);
}

// Four normals (past the batch's end (0, 0, 1)), one lane each.
template <class T>
Lanes3<T> loadNormals(const glm::vec3* p, std::size_t avail) {
  if constexpr (std::is_same_v<T, float>) {
    if (avail >= kLanes) {  // 48 contiguous bytes: x0 y0 z0 x1 | y1 z1 x2 y2 | z2 x3 y3 z3
      const float* f = &p[0].x;
      const V4<float> a = load4(f), b = load4(f + 4), c = load4(f + 8);
      const V4<float> xs = __builtin_shufflevector(a, b, 0, 3, 6, 5);
      const V4<float> ys = __builtin_shufflevector(a, b, 1, 4, 7, 6);
      const V4<float> zs = __builtin_shufflevector(a, b, 2, 5, 4, 7);
      return {__builtin_shufflevector(xs, c, 0, 1, 2, 5),
              __builtin_shufflevector(ys, c, 0, 1, 2, 6),
              __builtin_shufflevector(zs, c, 0, 1, 4, 7)};
    }
  }
  Lanes3<T> v;
  for (std::size_t k = 0; k < kLanes; ++k) {
    const glm::vec3 q = k < avail ? p[k] : glm::vec3(0.0f, 0.0f, 1.0f);
    v.x[k] = T(q.x);
    v.y[k] = T(q.y);
    v.z[k] = T(q.z);
  }
  return v;
}

}  // namespace

template <class T>
void transformNormals(const VertexPlan& plan, const VertexBatch& batch, SoaArrays<T, 3>& out) {
  const std::size_t n = batch.size();
  out.ensure(n);
  const glm::vec3* src = batch.normal.size() == n ? batch.normal.data() : nullptr;
  const glm::mat<3, 3, T, glm::defaultp> m(plan.normalMatrix);
  for (std::size_t i = 0; i < n; i += kLanes) {
    const Lanes3<T> v = src ? loadNormals<T>(src + i, n - i) : splat3(Vec3<T>(0, 0, 1));
    Lanes3<T> r;
    V4<T>* rc[3] = {&r.x, &r.y, &r.z};
#pragma GCC unroll 3
    for (int c = 0; c < 3; ++c) *rc[c] = (m[0][c] * v.x + m[1][c] * v.y) + m[2][c] * v.z;
    if (plan.normalMode == NormalMode::Rescale) {
      const T f = T(plan.rescaleFactor);
      r = {r.x * f, r.y * f, r.z * f};
    } else if (plan.normalMode == NormalMode::Normalize) {
      r = safeNormalize(r);
    }
    // A singular modelview gives inf/nan normals: light them as zero normals.
    const auto finite = (r.x - r.x == T(0)) & (r.y - r.y == T(0)) & (r.z - r.z == T(0));
    store3(out, i,
           Lanes3<T>{finite ? r.x : V4<T>{}, finite ? r.y : V4<T>{}, finite ? r.z : V4<T>{}});
  }
}

template void transformNormals<float>(const VertexPlan&, const VertexBatch&, SoaArrays<float, 3>&);
template void transformNormals<double>(const VertexPlan&, const VertexBatch&,
                                       SoaArrays<double, 3>&);

bool lightingNeedsEye(const VertexPlan& plan) {
  if (plan.localViewer) return true;
  for (int l = 0; l < plan.numLights; ++l)
    if (plan.lights[std::size_t(l)].positionEye.w != 0.0f) return true;
  return false;
}

ColorTarget colorTarget(raster::Vertex* win) {
  static_assert(raster::kSecondaryR == raster::kColorR + 4 && raster::kFog == raster::kColorR + 7);
  static_assert(sizeof(raster::Vertex) % sizeof(float) == 0);
  return {
      reinterpret_cast<float*>(win) + offsetof(raster::Vertex, v) / sizeof(float) + raster::kColorR,
      sizeof(raster::Vertex) / sizeof(float)};
}

ColorTarget colorTarget(LitColor* colors) {
  static_assert(sizeof(LitColor) == 8 * sizeof(float));
  return {reinterpret_cast<float*>(colors), 8};
}

void lightVertices(const VertexPlan& plan, const VertexBatch& batch,
                   const std::vector<glm::dvec4>& eye, LightingScratch& s,
                   const ColorTarget faces[2]) {
  if (plan.precision == VertexPrecision::Double)
    lightAll(plan, batch, eye, s.d, faces);
  else
    lightAll(plan, batch, eye, s.f, faces);
}

void lightVertices(const VertexPlan& plan, const VertexBatch& batch,
                   const std::vector<glm::dvec4>& eye, LightingScratch& s, LitColors& out) {
  for (auto& f : out.face) f.ensure(batch.size());
  const ColorTarget faces[2] = {colorTarget(out.face[0].data()), colorTarget(out.face[1].data())};
  lightVertices(plan, batch, eye, s, faces);
}

}  // namespace softgl::pipeline
