// Texture environment stages: the fixed modes per base format (table 3.22)
// and GL_COMBINE (tables 3.23, 3.24).
#include "raster/texture_env_stages.hpp"

#include <algorithm>
#include <utility>

namespace softgl::raster {
namespace {

constexpr bool hasColor(TexBaseFormat f) {
  return f != TexBaseFormat::Alpha;
}
constexpr bool hasAlpha(TexBaseFormat f) {
  return f == TexBaseFormat::Alpha || f == TexBaseFormat::LuminanceAlpha ||
         f == TexBaseFormat::Intensity || f == TexBaseFormat::RGBA;
}

// REPLACE, MODULATE, DECAL, BLEND and ADD. The sampler already expands the
// texel to (R,G,B,A) by the base format; the table decides which of Cf/Af
// the texture replaces. DECAL is undefined for ALPHA, LUMINANCE,
// LUMINANCE_ALPHA and INTENSITY: the colour passes through unchanged there,
// as in Mesa.
template <int U, TexEnvMode M, TexBaseFormat F>
void fixedEnvStage(FragmentContext& ctx, Span& s) {
  const int n = s.count;
  [[maybe_unused]] const std::array<float, 4>& cc = ctx.texture->units[U].env.color;
  for (int c = 0; c < 3; ++c) {
    float* cf = s.var[kColorR + c];
    const float* ct = s.texel[U][c];
    [[maybe_unused]] const float* at = s.texel[U][3];
    if constexpr (!hasColor(F)) break;
    if constexpr (M == TexEnvMode::Replace) {
      for (int i = 0; i < n; ++i) cf[i] = ct[i];
    } else if constexpr (M == TexEnvMode::Modulate) {
      for (int i = 0; i < n; ++i) cf[i] *= ct[i];
    } else if constexpr (M == TexEnvMode::Decal) {
      if constexpr (F == TexBaseFormat::RGB) {
        for (int i = 0; i < n; ++i) cf[i] = ct[i];
      } else if constexpr (F == TexBaseFormat::RGBA) {
        for (int i = 0; i < n; ++i) cf[i] = cf[i] * (1.0f - at[i]) + ct[i] * at[i];
      }
    } else if constexpr (M == TexEnvMode::Blend) {
      const float k = cc[static_cast<std::size_t>(c)];
      for (int i = 0; i < n; ++i) cf[i] = cf[i] * (1.0f - ct[i]) + k * ct[i];
    } else if constexpr (M == TexEnvMode::Add) {
      for (int i = 0; i < n; ++i) cf[i] = std::min(cf[i] + ct[i], 1.0f);
    }
  }
  float* af = s.var[kColorA];
  const float* at = s.texel[U][3];
  if constexpr (M == TexEnvMode::Decal || !hasAlpha(F)) {
    return;  // Af
  } else if constexpr (M == TexEnvMode::Replace) {
    for (int i = 0; i < n; ++i) af[i] = at[i];
  } else if constexpr (F == TexBaseFormat::Intensity && M == TexEnvMode::Blend) {
    for (int i = 0; i < n; ++i) af[i] = af[i] * (1.0f - at[i]) + cc[3] * at[i];
  } else if constexpr (F == TexBaseFormat::Intensity && M == TexEnvMode::Add) {
    for (int i = 0; i < n; ++i) af[i] = std::min(af[i] + at[i], 1.0f);
  } else {
    for (int i = 0; i < n; ++i) af[i] *= at[i];  // MODULATE, BLEND, ADD: Af * At
  }
}

constexpr int argCount(CombineFunc f) {
  switch (f) {
    case CombineFunc::Replace:
      return 1;
    case CombineFunc::Interpolate:
      return 3;
    default:
      return 2;
  }
}

alignas(32) const float kZeros[Span::kMax] = {};

struct CombineArgs {
  alignas(32) float v[3][4][Span::kMax];  // argument j, channel c (RGB of the RGB args, A of alpha)
  alignas(32) float constant[4][Span::kMax];
};

const float* sourceChannel(FragmentContext& ctx, Span& s, CombineArgs& a, CombineSource src, int c,
                           int unit) {
  switch (src) {
    case CombineSource::Texture0:
    case CombineSource::Texture1:
    case CombineSource::Texture2:
    case CombineSource::Texture3:
      return s.texel[static_cast<int>(src)][c];
    case CombineSource::Constant: {
      const float k =
          ctx.texture->units[static_cast<std::size_t>(unit)].env.color[static_cast<std::size_t>(c)];
      std::fill_n(a.constant[c], s.count, k);
      return a.constant[c];
    }
    case CombineSource::Primary:
      return s.primary[c];
    case CombineSource::Previous:
      return s.var[kColorR + c];
    case CombineSource::Zero:
      break;
  }
  return kZeros;
}

// arg = operand(source) for one channel; c is 0..2 for RGB arguments, 3 for alpha.
void loadArg(FragmentContext& ctx, Span& s, CombineArgs& a, int j, int c, CombineSource src,
             CombineOperand op, int unit) {
  const bool alpha = op == CombineOperand::SrcAlpha || op == CombineOperand::OneMinusSrcAlpha;
  const float* p = sourceChannel(ctx, s, a, src, alpha ? 3 : c, unit);
  float* out = a.v[j][c];
  const int n = s.count;
  if (op == CombineOperand::SrcColor || op == CombineOperand::SrcAlpha)
    std::copy_n(p, n, out);
  else
    for (int i = 0; i < n; ++i) out[i] = 1.0f - p[i];
}

template <CombineFunc F>
inline float combine(float a0, float a1, float a2) {
  if constexpr (F == CombineFunc::Replace) return a0;
  if constexpr (F == CombineFunc::Modulate) return a0 * a1;
  if constexpr (F == CombineFunc::Add) return a0 + a1;
  if constexpr (F == CombineFunc::AddSigned) return a0 + a1 - 0.5f;
  if constexpr (F == CombineFunc::Interpolate) return a0 * a2 + a1 * (1.0f - a2);
  if constexpr (F == CombineFunc::Subtract) return a0 - a1;
  return 0.0f;
}

constexpr bool isDot3(CombineFunc f) {
  return f == CombineFunc::Dot3Rgb || f == CombineFunc::Dot3Rgba;
}

template <int U, CombineFunc RF, CombineFunc AF>
void combineStage(FragmentContext& ctx, Span& s) {
  const TexEnvPlan& e = ctx.texture->units[U].env;
  CombineArgs a;
  for (int j = 0; j < argCount(RF); ++j)
    for (int c = 0; c < 3; ++c) loadArg(ctx, s, a, j, c, e.rgbSource[j], e.rgbOperand[j], U);
  constexpr bool alphaFromDot = RF == CombineFunc::Dot3Rgba;
  if constexpr (!alphaFromDot) {
    for (int j = 0; j < argCount(AF); ++j)
      loadArg(ctx, s, a, j, 3, e.alphaSource[j], e.alphaOperand[j], U);
  }
  const int n = s.count;
  const float rs = e.rgbScale, as = e.alphaScale;
  if constexpr (isDot3(RF)) {
    for (int i = 0; i < n; ++i) {
      float d = 0.0f;
      for (int c = 0; c < 3; ++c) d += (a.v[0][c][i] - 0.5f) * (a.v[1][c][i] - 0.5f);
      d *= 4.0f;
      const float rgb = std::clamp(d * rs, 0.0f, 1.0f);
      for (int c = 0; c < 3; ++c) s.var[kColorR + c][i] = rgb;
      if constexpr (alphaFromDot) s.var[kColorA][i] = std::clamp(d * as, 0.0f, 1.0f);
    }
  } else {
    for (int c = 0; c < 3; ++c) {
      float* out = s.var[kColorR + c];
      const float* a0 = a.v[0][c];
      const float* a1 = a.v[1][c];
      const float* a2 = a.v[2][c];
      for (int i = 0; i < n; ++i)
        out[i] = std::clamp(combine<RF>(a0[i], a1[i], a2[i]) * rs, 0.0f, 1.0f);
    }
  }
  if constexpr (!alphaFromDot) {
    float* out = s.var[kColorA];
    const float* a0 = a.v[0][3];
    const float* a1 = a.v[1][3];
    const float* a2 = a.v[2][3];
    for (int i = 0; i < n; ++i)
      out[i] = std::clamp(combine<AF>(a0[i], a1[i], a2[i]) * as, 0.0f, 1.0f);
  }
}

void savePrimary(FragmentContext&, Span& s) {
  for (int c = 0; c < 4; ++c) std::copy_n(s.var[kColorR + c], s.count, s.primary[c]);
}

// Tables of instances, indexed by the plan's enums.
constexpr int kModes = 5, kFormats = 7, kRgbFuncs = 8, kAlphaFuncs = 6;

template <int U, std::size_t... I>
constexpr std::array<SpanStage, sizeof...(I)> fixedTable(std::index_sequence<I...>) {
  return {&fixedEnvStage<U, static_cast<TexEnvMode>(I / kFormats),
                         static_cast<TexBaseFormat>(I % kFormats)>...};
}

template <int U, std::size_t... I>
constexpr std::array<SpanStage, sizeof...(I)> combineTable(std::index_sequence<I...>) {
  return {&combineStage<U, static_cast<CombineFunc>(I / kAlphaFuncs),
                        static_cast<CombineFunc>(I % kAlphaFuncs)>...};
}

template <int U>
SpanStage envStageOf(const TextureUnitPlan& unit) {
  const TexEnvPlan& e = unit.env;
  if (e.mode == TexEnvMode::Combine) {
    static constexpr auto table =
        combineTable<U>(std::make_index_sequence<kRgbFuncs * kAlphaFuncs>());
    return table[static_cast<std::size_t>(e.rgbFunc) * kAlphaFuncs +
                 static_cast<std::size_t>(e.alphaFunc)];
  }
  static constexpr auto table = fixedTable<U>(std::make_index_sequence<kModes * kFormats>());
  // A depth texture contributes as a luminance one unless the sampler says otherwise.
  const TexBaseFormat f =
      unit.baseFormat == TexBaseFormat::Depth ? TexBaseFormat::Luminance : unit.baseFormat;
  return table[static_cast<std::size_t>(e.mode) * kFormats + static_cast<std::size_t>(f)];
}

}  // namespace

SpanStage envStageFor(const TextureUnitPlan& unit, int unitIndex) {
  switch (unitIndex) {
    case 0:
      return envStageOf<0>(unit);
    case 1:
      return envStageOf<1>(unit);
    case 2:
      return envStageOf<2>(unit);
    default:
      return envStageOf<3>(unit);
  }
}

SpanStage savePrimaryStage() {
  return &savePrimary;
}

}  // namespace softgl::raster
