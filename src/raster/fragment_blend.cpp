// Blending (GL 1.5 §4.1.7): result = eq(S * sf, D * df) per channel, with
// the RGB and alpha factors chosen separately (glBlendFuncSeparate). The
// equation and the buffer format are template parameters; the factors are
// per-span loops picked from a table, so no fragment loop switches on state.
#include <algorithm>

#include "raster/color_format.hpp"
#include "raster/fragment_ops_stages.hpp"
#include "raster/framebuffer_access.hpp"

namespace softgl::raster {
namespace {

struct BlendInputs {
  const float* src[4];
  const float (*dst)[Span::kMax];
  const float* constant;
};

// Factor of channel c (0-3) for fragment i.
template <BlendFactor F>
inline float factorOf(const BlendInputs& in, int c, int i) {
  const float s = in.src[c][i], d = in.dst[c][i];
  const float sa = in.src[3][i], da = in.dst[3][i];
  const float k = in.constant[c], ka = in.constant[3];
  using B = BlendFactor;
  if constexpr (F == B::Zero) return 0.0f;
  if constexpr (F == B::One) return 1.0f;
  if constexpr (F == B::SrcColor) return s;
  if constexpr (F == B::OneMinusSrcColor) return 1.0f - s;
  if constexpr (F == B::DstColor) return d;
  if constexpr (F == B::OneMinusDstColor) return 1.0f - d;
  if constexpr (F == B::SrcAlpha) return sa;
  if constexpr (F == B::OneMinusSrcAlpha) return 1.0f - sa;
  if constexpr (F == B::DstAlpha) return da;
  if constexpr (F == B::OneMinusDstAlpha) return 1.0f - da;
  if constexpr (F == B::ConstantColor) return k;
  if constexpr (F == B::OneMinusConstantColor) return 1.0f - k;
  if constexpr (F == B::ConstantAlpha) return ka;
  if constexpr (F == B::OneMinusConstantAlpha) return 1.0f - ka;
  // SRC_ALPHA_SATURATE: min(As, 1 - Ad) for RGB, 1 for alpha.
  return c == 3 ? 1.0f : std::min(sa, 1.0f - da);
}

using FactorLoop = void (*)(const BlendInputs&, int c, int n, float* out);

template <BlendFactor F>
void factorLoop(const BlendInputs& in, int c, int n, float* out) {
  for (int i = 0; i < n; ++i) out[i] = factorOf<F>(in, c, i);
}

template <std::size_t... I>
constexpr std::array<FactorLoop, sizeof...(I)> factorTable(std::index_sequence<I...>) {
  return {&factorLoop<static_cast<BlendFactor>(I)>...};
}
constexpr auto kFactorLoops = factorTable(
    std::make_index_sequence<static_cast<std::size_t>(BlendFactor::SrcAlphaSaturate) + 1>{});

template <BlendEquation E>
inline float combine(float s, float sf, float d, float df) {
  if constexpr (E == BlendEquation::Add) return s * sf + d * df;
  if constexpr (E == BlendEquation::Subtract) return s * sf - d * df;
  if constexpr (E == BlendEquation::ReverseSubtract) return d * df - s * sf;
  if constexpr (E == BlendEquation::Min) return std::min(s, d);
  return std::max(s, d);
}

template <ColorFormat Fmt, BlendEquation E>
void blendStage(FragmentContext& ctx, Span& s) {
  constexpr bool kFixed = Fmt != ColorFormat::RGBA32F;
  const ColorBuffer& cb = *ctx.target;
  alignas(32) float dst[4][Span::kMax];
  const uint8_t* p = pixelRow(cb, s.y) + static_cast<std::ptrdiff_t>(s.x) * bytesPerPixel(Fmt);
  for (int i = 0; i < s.count; ++i, p += bytesPerPixel(Fmt)) {
    const std::array<float, 4> d = loadPixel<Fmt>(p);
    for (int c = 0; c < 4; ++c) dst[c][i] = d[static_cast<std::size_t>(c)];
  }
  // Fixed-point buffers blend the colour as it would be stored: in [0,1].
  if constexpr (kFixed) {
    for (int c = 0; c < 4; ++c)
      for (int i = 0; i < s.count; ++i) s.var[kColorR + c][i] = clamp01(s.var[kColorR + c][i]);
  }
  const BlendPlan& b = ctx.ops->blend;
  const BlendInputs in{
      {s.var[kColorR], s.var[kColorG], s.var[kColorB], s.var[kColorA]}, dst, b.color.data()};
  alignas(32) float result[4][Span::kMax];
  alignas(32) float sf[Span::kMax];
  alignas(32) float df[Span::kMax];
  for (int c = 0; c < 4; ++c) {
    if constexpr (E == BlendEquation::Min || E == BlendEquation::Max) {
      // MIN and MAX ignore the factors.
      for (int i = 0; i < s.count; ++i) result[c][i] = combine<E>(in.src[c][i], 1, dst[c][i], 1);
    } else {
      const BlendFactor fs = c < 3 ? b.srcRGB : b.srcAlpha;
      const BlendFactor fd = c < 3 ? b.dstRGB : b.dstAlpha;
      kFactorLoops[static_cast<std::size_t>(fs)](in, c, s.count, sf);
      kFactorLoops[static_cast<std::size_t>(fd)](in, c, s.count, df);
      for (int i = 0; i < s.count; ++i)
        result[c][i] = combine<E>(in.src[c][i], sf[i], dst[c][i], df[i]);
    }
  }
  for (int c = 0; c < 4; ++c) std::copy_n(result[c], s.count, s.var[kColorR + c]);
}

}  // namespace

SpanStage blendStageFor(ColorFormat format, BlendEquation eq) {
  return withFormat(format, [&](auto f) -> SpanStage {
    constexpr ColorFormat F = decltype(f)::value;
    switch (eq) {
      case BlendEquation::Add:
        return &blendStage<F, BlendEquation::Add>;
      case BlendEquation::Subtract:
        return &blendStage<F, BlendEquation::Subtract>;
      case BlendEquation::ReverseSubtract:
        return &blendStage<F, BlendEquation::ReverseSubtract>;
      case BlendEquation::Min:
        return &blendStage<F, BlendEquation::Min>;
      case BlendEquation::Max:
        break;
    }
    return &blendStage<F, BlendEquation::Max>;
  });
}

}  // namespace softgl::raster
