#pragma once
// The sampling routine of one texture unit over a span, as a template over
// what the plan fixes (target, filters, wrap, depth), GL 1.5 §3.8.8-3.8.9:
// coordinates divided by q, lambda from the coordinate derivatives per
// fragment, level selection, wrap, nearest/linear filtering, the border.
// Included only by the texture_sampling_*.cpp files that instantiate it.
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "raster/sampler_plan.hpp"
#include "raster/span.hpp"

namespace softgl::raster::sampling {

// Wrap selections: the five GL modes when s, t (and r) agree, or Mixed
// (chosen per coordinate from the plan).
enum class WrapSel : uint8_t { Repeat, Clamp, ClampToEdge, ClampToBorder, MirroredRepeat, Mixed };

constexpr int dimsOf(TexTarget t) {
  return t == TexTarget::T1D ? 1 : t == TexTarget::T3D ? 3 : 2;
}
constexpr bool isMipmap(TexFilter f) {
  return f != TexFilter::Nearest && f != TexFilter::Linear;
}
constexpr bool linearWithin(TexFilter f) {  // the filter within one level
  return f == TexFilter::Linear || f == TexFilter::LinearMipmapNearest ||
         f == TexFilter::LinearMipmapLinear;
}

// Keeps a coordinate finite and within int range, so floor() converts safely;
// beyond 2^23 a float has no fraction left, so nothing visible changes.
inline float sane(float u) {
  if (!(u == u)) return 0.0f;  // NaN
  return std::clamp(u, -8388608.0f, 8388608.0f);
}

// floor() of a float within int range (every caller passes a sane() or clamped
// value): the truncation, one less when it rounded up. Exact, and without the
// libm call or rounding-mode sequence std::floor costs on baseline x86-64.
inline float ffloor(float u) {
  const float t = static_cast<float>(static_cast<int>(u));
  return t > u ? t - 1.0f : t;
}

inline int ifloor(float u) {
  const int t = static_cast<int>(u);
  return static_cast<float>(t) > u ? t - 1 : t;
}

inline float mirror(float s) {
  const float f = ffloor(s);
  const float frac = s - f;
  return (static_cast<int64_t>(f) & 1) ? 1.0f - frac : frac;
}

// Index of the nearest texel along one axis of n texels (§3.8.8): in
// [-1, n] for the modes that can reach the border, [0, n) otherwise.
inline int wrapNearest(TexWrap w, float s, int n, float fn) {
  switch (w) {
    case TexWrap::Repeat: {
      const int i = ifloor(sane(s * fn)) % n;
      return i < 0 ? i + n : i;
    }
    case TexWrap::Clamp:
    case TexWrap::ClampToEdge:
      return std::clamp(ifloor(sane(s * fn)), 0, n - 1);
    case TexWrap::ClampToBorder:
      return std::clamp(ifloor(sane(s * fn)), -1, n);
    case TexWrap::MirroredRepeat:
      return std::clamp(ifloor(mirror(sane(s)) * fn), 0, n - 1);
  }
  return 0;
}

// The two texels and the weight of the second for linear filtering.
inline void wrapLinear(TexWrap w, float s, int n, float fn, int& i0, int& i1, float& a) {
  float u = 0;
  switch (w) {
    case TexWrap::Repeat: {
      u = sane(s * fn) - 0.5f;
      const float f = ffloor(u);
      a = u - f;
      i0 = static_cast<int>(f) % n;
      if (i0 < 0) i0 += n;
      i1 = i0 + 1 == n ? 0 : i0 + 1;
      return;
    }
    case TexWrap::Clamp:
      u = std::clamp(sane(s), 0.0f, 1.0f) * fn - 0.5f;
      break;
    case TexWrap::ClampToEdge:
      u = std::clamp(sane(s) * fn, 0.5f, fn - 0.5f) - 0.5f;
      break;
    case TexWrap::ClampToBorder:
      u = std::clamp(sane(s) * fn, -0.5f, fn + 0.5f) - 0.5f;
      break;
    case TexWrap::MirroredRepeat:
      u = std::clamp(mirror(sane(s)) * fn, 0.5f, fn - 0.5f) - 0.5f;
      break;
  }
  const float f = ffloor(u);
  a = u - f;
  i0 = static_cast<int>(f);
  i1 = i0 + 1;
  // Clamp keeps [-1, n] (border texels); the others stay inside.
  const int lo = (w == TexWrap::Clamp || w == TexWrap::ClampToBorder) ? -1 : 0;
  const int hi = (w == TexWrap::Clamp || w == TexWrap::ClampToBorder) ? n : n - 1;
  i0 = std::clamp(i0, lo, hi);
  i1 = std::clamp(i1, lo, hi);
}

template <WrapSel W>
inline TexWrap modeOf(const SamplerPlan& p, int axis) {
  if constexpr (W == WrapSel::Mixed) {
    return p.wrap[static_cast<std::size_t>(axis)];
  } else {
    return static_cast<TexWrap>(W);
  }
}

// Can an index of this wrap leave the stored image (then the border colour)?
template <WrapSel W>
constexpr bool mayLeave() {
  return W == WrapSel::Clamp || W == WrapSel::ClampToBorder || W == WrapSel::Mixed;
}

struct Texel {
  float c[4];
};

// b / 255 for every byte, so a texel costs four loads instead of four
// conversions and multiplies (the same values: each entry is b * (1/255)).
struct ByteToUnit {
  float v[256];
  constexpr ByteToUnit() : v{} {
    for (int b = 0; b < 256; ++b) v[b] = static_cast<float>(b) * (1.0f / 255.0f);
  }
};
inline constexpr ByteToUnit kByteToUnit{};

// Fetches texel (i, j, k) of a level: stored texels (border included), or the
// border colour outside them. Depth texels go through the comparison.
template <int Dims, WrapSel W, bool Depth>
inline void fetch(const SamplerPlan& p, const TexLevel& l, int i, int j, int k, float r,
                  float* out) {
  const int b = l.border;
  if constexpr (mayLeave<W>()) {
    bool outside = i < -b || i >= l.width + b;
    if constexpr (Dims >= 2) outside = outside || j < -b || j >= l.height + b;
    if constexpr (Dims >= 3) outside = outside || k < -b || k >= l.depth + b;
    if (outside) {
      if constexpr (Depth) {
        out[0] = p.borderColor[0];
      } else {
        for (int c = 0; c < 4; ++c) out[c] = p.borderColor[static_cast<std::size_t>(c)];
      }
      return;
    }
  }
  std::ptrdiff_t idx = i + b;
  if constexpr (Dims >= 2) idx += static_cast<std::ptrdiff_t>(j + b) * l.stride;
  if constexpr (Dims >= 3) idx += static_cast<std::ptrdiff_t>(k + b) * l.stride * l.rowsPerImage;
  if constexpr (Depth) {
    const float d = l.depthTexels[idx];
    float v = d;
    switch (p.compare) {
      case DepthCompare::None:
        break;
      case DepthCompare::Never:
        v = 0;
        break;
      case DepthCompare::Less:
        v = r < d ? 1.0f : 0.0f;
        break;
      case DepthCompare::Equal:
        v = r == d ? 1.0f : 0.0f;
        break;
      case DepthCompare::LEqual:
        v = r <= d ? 1.0f : 0.0f;
        break;
      case DepthCompare::Greater:
        v = r > d ? 1.0f : 0.0f;
        break;
      case DepthCompare::NotEqual:
        v = r != d ? 1.0f : 0.0f;
        break;
      case DepthCompare::GEqual:
        v = r >= d ? 1.0f : 0.0f;
        break;
      case DepthCompare::Always:
        v = 1;
        break;
    }
    out[0] = v;
  } else {
    const uint8_t* t = l.rgba + 4 * idx;
    for (int c = 0; c < 4; ++c) out[c] = kByteToUnit.v[t[c]];
  }
}

// One level, nearest or linear, at normalized coordinates (s, t, r).
template <int Dims, WrapSel W, bool Depth, bool Linear>
inline void sampleLevel(const SamplerPlan& p, const TexLevel& l, float s, float t, float r,
                        float rRef, float* out) {
  constexpr int N = Depth ? 1 : 4;
  if constexpr (!Linear) {
    const int i = wrapNearest(modeOf<W>(p, 0), s, l.width, l.fw);
    const int j = Dims >= 2 ? wrapNearest(modeOf<W>(p, 1), t, l.height, l.fh) : 0;
    const int k = Dims >= 3 ? wrapNearest(modeOf<W>(p, 2), r, l.depth, l.fd) : 0;
    fetch<Dims, W, Depth>(p, l, i, j, k, rRef, out);
  } else {
    int i0, i1, j0 = 0, j1 = 0, k0 = 0, k1 = 0;
    float a = 0, bw = 0, g = 0;
    wrapLinear(modeOf<W>(p, 0), s, l.width, l.fw, i0, i1, a);
    if constexpr (Dims >= 2) wrapLinear(modeOf<W>(p, 1), t, l.height, l.fh, j0, j1, bw);
    if constexpr (Dims == 2 && !Depth && !mayLeave<W>()) {
      // Bilinear inside the stored image (the common case): the same weights
      // and the same order of sums as the general loop below, four texels
      // addressed once.
      const int b = l.border;
      const uint8_t* r0 = l.rgba + 4 * (static_cast<std::ptrdiff_t>(j0 + b) * l.stride + b);
      const uint8_t* r1 = l.rgba + 4 * (static_cast<std::ptrdiff_t>(j1 + b) * l.stride + b);
      const uint8_t *t00 = r0 + 4 * i0, *t10 = r0 + 4 * i1, *t01 = r1 + 4 * i0, *t11 = r1 + 4 * i1;
      const float w00 = (1.0f - a) * (1.0f - bw), w10 = a * (1.0f - bw), w01 = (1.0f - a) * bw,
                  w11 = a * bw;
      const float* u = kByteToUnit.v;
      for (int c = 0; c < 4; ++c)
        out[c] = w00 * u[t00[c]] + w10 * u[t10[c]] + w01 * u[t01[c]] + w11 * u[t11[c]];
      return;
    }
    if constexpr (Dims >= 3) wrapLinear(modeOf<W>(p, 2), r, l.depth, l.fd, k0, k1, g);
    float acc[4] = {0, 0, 0, 0};
    float tx[4];
    constexpr int kCorners = Dims == 1 ? 2 : Dims == 2 ? 4 : 8;
    for (int n = 0; n < kCorners; ++n) {
      const bool hi = n & 1, hj = n & 2, hk = n & 4;
      float wgt = hi ? a : 1.0f - a;
      if constexpr (Dims >= 2) wgt *= hj ? bw : 1.0f - bw;
      if constexpr (Dims >= 3) wgt *= hk ? g : 1.0f - g;
      fetch<Dims, W, Depth>(p, l, hi ? i1 : i0, hj ? j1 : j0, hk ? k1 : k0, rRef, tx);
      for (int c = 0; c < N; ++c) acc[c] += wgt * tx[c];
    }
    for (int c = 0; c < N; ++c) out[c] = acc[c];
  }
}

// Per-fragment derivative of varying k from the primitive's gradients.
inline void coordDeriv(const TexDerivatives& d, int varying, float c, float invQ, float& dx,
                       float& dy) {
  const int k = varying - kTexCoord0;
  if (d.perspective) {
    dx = (d.dx[static_cast<std::size_t>(k)] - c * d.qdx) * invQ;
    dy = (d.dy[static_cast<std::size_t>(k)] - c * d.qdy) * invQ;
  } else {
    dx = d.dx[static_cast<std::size_t>(k)];
    dy = d.dy[static_cast<std::size_t>(k)];
  }
}

// The cube face of direction (x, y, z) and its coordinates (GL 1.5 table 3.19).
struct CubeCoord {
  int face;
  float sc, tc, ma;  // ma: |major axis|, signed sc/tc as the table says
};
inline CubeCoord cubeFace(float x, float y, float z) {
  const float ax = std::fabs(x), ay = std::fabs(y), az = std::fabs(z);
  if (ax >= ay && ax >= az) return x >= 0 ? CubeCoord{0, -z, -y, ax} : CubeCoord{1, z, -y, ax};
  if (ay >= az) return y >= 0 ? CubeCoord{2, x, z, ay} : CubeCoord{3, x, -z, ay};
  return z >= 0 ? CubeCoord{4, x, -y, az} : CubeCoord{5, -x, -y, az};
}

template <TexTarget T, TexFilter Min, TexFilter Mag, WrapSel W, bool Depth>
void sampleSpan(const SamplerPlan& p, Span& s, int unit) {
  constexpr int Dims = dimsOf(T);
  constexpr bool kLambda = isMipmap(Min) || Min != Mag;
  constexpr int N = Depth ? 1 : 4;
  const int base = kTexCoord0 + 4 * unit;
  const float* S = s.var[base];
  const float* Tc = s.var[base + 1];
  const float* R = s.var[base + 2];
  const float* Q = s.var[base + 3];
  float* out[4] = {s.texel[unit][0], s.texel[unit][1], s.texel[unit][2], s.texel[unit][3]};
  const TexDerivatives& d = s.texDeriv;
  const int last = p.levelCount - 1;
  for (int i = 0; i < s.count; ++i) {
    if (!s.live[i]) continue;
    float cs, ct = 0, cr = 0, rRef = 0;
    int face = 0;
    float lambda = 0;
    [[maybe_unused]] const float invQ = d.perspective ? s.w[i] : 1.0f;
    if constexpr (T == TexTarget::Cube) {
      // q is ignored: (s, t, r) is a direction.
      const CubeCoord cc = cubeFace(S[i], Tc[i], R[i]);
      face = cc.face;
      const float inv = cc.ma > 0 ? 1.0f / cc.ma : 0.0f;
      cs = 0.5f * (cc.sc * inv + 1.0f);
      ct = 0.5f * (cc.tc * inv + 1.0f);
      if constexpr (kLambda) {
        // Face coordinates' derivatives: d(sc/ma)/dx = (dsc - (sc/ma) dma) / ma.
        float dd[3][2];
        coordDeriv(d, base, S[i], invQ, dd[0][0], dd[0][1]);
        coordDeriv(d, base + 1, Tc[i], invQ, dd[1][0], dd[1][1]);
        coordDeriv(d, base + 2, R[i], invQ, dd[2][0], dd[2][1]);
        // Which raw coordinate (and sign) each face coordinate is.
        static constexpr int kS[6] = {2, 2, 0, 0, 0, 0}, kT[6] = {1, 1, 2, 2, 1, 1},
                             kM[6] = {0, 0, 1, 1, 2, 2};
        static constexpr float sS[6] = {-1, 1, 1, 1, 1, -1}, sT[6] = {-1, -1, 1, -1, -1, -1},
                               sM[6] = {1, -1, 1, -1, 1, -1};
        const float size = p.levels[static_cast<std::size_t>(face)][0].fw;  // square faces
        float rho2[2];
        for (int a = 0; a < 2; ++a) {
          const float dsc = sS[face] * dd[kS[face]][a], dtc = sT[face] * dd[kT[face]][a];
          const float dma = sM[face] * dd[kM[face]][a];
          const float du = 0.5f * size * (dsc - cc.sc * inv * dma) * inv;
          const float dv = 0.5f * size * (dtc - cc.tc * inv * dma) * inv;
          rho2[a] = du * du + dv * dv;
        }
        lambda = 0.5f * std::log2(std::max(rho2[0], rho2[1]));
      }
    } else {
      const float q = Q[i];
      const float iq = q != 0.0f ? 1.0f / q : 0.0f;
      cs = S[i] * iq;
      if constexpr (Dims >= 2) ct = Tc[i] * iq;
      if constexpr (Dims >= 3 || Depth) cr = R[i] * iq;
      if constexpr (Depth) rRef = std::clamp(sane(cr), 0.0f, 1.0f);
      if constexpr (kLambda) {
        float qx, qy;
        coordDeriv(d, base + 3, q, invQ, qx, qy);
        const TexLevel& l0 = p.levels[0][0];
        const float sizes[3] = {l0.fw, l0.fh, l0.fd};
        const float vals[3] = {cs, ct, cr};
        const float* raw[3] = {S, Tc, R};
        float rx = 0, ry = 0;
        for (int a = 0; a < Dims; ++a) {
          float cx, cy;
          coordDeriv(d, base + a, raw[a][i], invQ, cx, cy);
          // d(c/q) = (dc - (c/q) dq) / q, scaled to texels.
          const float ux = (cx - vals[a] * qx) * iq * sizes[a];
          const float uy = (cy - vals[a] * qy) * iq * sizes[a];
          rx += ux * ux;
          ry += uy * uy;
        }
        lambda = 0.5f * std::log2(std::max(rx, ry));
      }
    }
    float texel[4] = {0, 0, 0, 1};
    const auto& levels = p.levels[static_cast<std::size_t>(face)];
    if constexpr (!kLambda) {
      sampleLevel<Dims, W, Depth, linearWithin(Mag)>(p, levels[0], cs, ct, cr, rRef, texel);
    } else {
      lambda = lambda + p.lodBias;
      if (!(lambda == lambda)) lambda = p.minLod;
      lambda = std::clamp(lambda, p.minLod, p.maxLod);
      if (lambda <= p.magSwitch) {
        sampleLevel<Dims, W, Depth, linearWithin(Mag)>(p, levels[0], cs, ct, cr, rRef, texel);
      } else if constexpr (!isMipmap(Min)) {
        sampleLevel<Dims, W, Depth, linearWithin(Min)>(p, levels[0], cs, ct, cr, rRef, texel);
      } else if constexpr (Min == TexFilter::NearestMipmapNearest ||
                           Min == TexFilter::LinearMipmapNearest) {
        // d = ceil(lambda + 1/2) - 1 above 1/2, the base level below.
        const int lv =
            lambda <= 0.5f
                ? 0
                : std::min(static_cast<int>(std::ceil(std::min(lambda, 64.0f) + 0.5f)) - 1, last);
        sampleLevel<Dims, W, Depth, linearWithin(Min)>(p, levels[static_cast<std::size_t>(lv)], cs,
                                                       ct, cr, rRef, texel);
      } else {
        const float lc = std::min(lambda, 64.0f);
        const int d1 = std::min(ifloor(lc), last);
        if (d1 >= last) {
          sampleLevel<Dims, W, Depth, linearWithin(Min)>(p, levels[static_cast<std::size_t>(last)],
                                                         cs, ct, cr, rRef, texel);
        } else {
          float t2[4] = {0, 0, 0, 1};
          sampleLevel<Dims, W, Depth, linearWithin(Min)>(p, levels[static_cast<std::size_t>(d1)],
                                                         cs, ct, cr, rRef, texel);
          sampleLevel<Dims, W, Depth, linearWithin(Min)>(
              p, levels[static_cast<std::size_t>(d1 + 1)], cs, ct, cr, rRef, t2);
          const float f = lc - ffloor(lc);
          for (int c = 0; c < N; ++c) texel[c] = (1.0f - f) * texel[c] + f * t2[c];
        }
      }
    }
    if constexpr (Depth) {
      const float v = texel[0];
      switch (p.depthMode) {
        case DepthMode::Luminance:
          texel[0] = texel[1] = texel[2] = v;
          texel[3] = 1.0f;
          break;
        case DepthMode::Intensity:
          texel[0] = texel[1] = texel[2] = texel[3] = v;
          break;
        case DepthMode::Alpha:
          texel[0] = texel[1] = texel[2] = 0.0f;
          texel[3] = v;
          break;
      }
    }
    for (int c = 0; c < 4; ++c) out[c][i] = texel[c];
  }
}

}  // namespace softgl::raster::sampling
