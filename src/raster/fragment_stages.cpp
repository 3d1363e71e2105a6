// The span stages: polygon stipple, depth test, colour sum, colour mask and write.
#include "raster/fragment_stages.hpp"

#include <algorithm>

#include "raster/color_format.hpp"
#include "raster/framebuffer_access.hpp"
#include "raster/texture_stages.hpp"

namespace softgl::raster {
namespace {

void polygonStippleStage(FragmentContext& ctx, Span& s) {
  const uint32_t row = ctx.polygonStipple[static_cast<std::size_t>(s.y & 31)];
  for (int i = 0; i < s.count; ++i) {
    const unsigned bit = 31u - static_cast<unsigned>((s.x + i) & 31);
    s.live[i] = static_cast<uint8_t>(s.live[i] & ((row >> bit) & 1u));
  }
}

// GL 1.5 §3.9: with the colour sum on, the secondary RGB is added to the
// primary colour and the sum clamped to [0,1]. It only changes colour, so it
// runs after the depth test, on the fragments that survived.
void colorSumStage(FragmentContext&, Span& s) {
  for (int c = 0; c < 3; ++c) {
    float* primary = s.var[kColorR + c];
    const float* secondary = s.var[kSecondaryR + c];
    for (int i = 0; i < s.count; ++i) primary[i] = std::min(primary[i] + secondary[i], 1.0f);
  }
}

template <CompareFunc F>
inline bool depthPasses(uint32_t frag, uint32_t stored) {
  if constexpr (F == CompareFunc::Never) return false;
  if constexpr (F == CompareFunc::Less) return frag < stored;
  if constexpr (F == CompareFunc::Equal) return frag == stored;
  if constexpr (F == CompareFunc::LEqual) return frag <= stored;
  if constexpr (F == CompareFunc::Greater) return frag > stored;
  if constexpr (F == CompareFunc::NotEqual) return frag != stored;
  if constexpr (F == CompareFunc::GEqual) return frag >= stored;
  return true;
}

template <CompareFunc F, bool Write>
void depthStage(FragmentContext& ctx, Span& s) {
  uint32_t* d =
      ctx.fb->depth.values.data() + static_cast<std::ptrdiff_t>(s.y) * ctx.fb->width() + s.x;
  for (int i = 0; i < s.count; ++i) {
    const bool pass = s.live[i] && depthPasses<F>(s.z[i], d[i]);
    if constexpr (Write) {
      if (pass) d[i] = s.z[i];
    }
    s.live[i] = pass ? 1 : 0;
  }
}

template <bool Write>
SpanStage depthStageFor(CompareFunc f) {
  switch (f) {
    case CompareFunc::Never:
      return &depthStage<CompareFunc::Never, Write>;
    case CompareFunc::Less:
      return &depthStage<CompareFunc::Less, Write>;
    case CompareFunc::Equal:
      return &depthStage<CompareFunc::Equal, Write>;
    case CompareFunc::LEqual:
      return &depthStage<CompareFunc::LEqual, Write>;
    case CompareFunc::Greater:
      return &depthStage<CompareFunc::Greater, Write>;
    case CompareFunc::NotEqual:
      return &depthStage<CompareFunc::NotEqual, Write>;
    case CompareFunc::GEqual:
      return &depthStage<CompareFunc::GEqual, Write>;
    case CompareFunc::Always:
      break;
  }
  return &depthStage<CompareFunc::Always, Write>;
}

template <ColorFormat F, unsigned Mask, bool Clamp>
void colorWriteStage(FragmentContext& ctx, Span& s) {
  uint8_t* p = pixelRow(ctx.fb->color, s.y) + static_cast<std::ptrdiff_t>(s.x) * bytesPerPixel(F);
  const float* r = s.var[kColorR];
  const float* g = s.var[kColorG];
  const float* b = s.var[kColorB];
  const float* a = s.var[kColorA];
  uint64_t n = 0;
  for (int i = 0; i < s.count; ++i, p += bytesPerPixel(F)) {
    if (!s.live[i]) continue;
    storePixel<F, Mask, Clamp>(p, r[i], g[i], b[i], a[i]);
    ++n;
  }
  ctx.written += n;
}

// All colour channels masked off: fragments still count (and wrote depth).
void countStage(FragmentContext& ctx, Span& s) {
  uint64_t n = 0;
  for (int i = 0; i < s.count; ++i) n += s.live[i];
  ctx.written += n;
}

SpanStage colorWriteFor(const ColorBuffer& cb, const std::array<bool, 4>& mask) {
  unsigned m = 0;
  for (unsigned i = 0; i < 4; ++i)
    if (mask[i]) m |= 1u << i;
  // Channels the format does not store are not worth a masked path.
  if (cb.alphaBits() == 0) m |= 8u;
  if ((m & 7u) == 0 && cb.alphaBits() == 0) m = 0;
  if (m == 0 || cb.base == nullptr) return &countStage;
  return withFormat(cb.format, [&](auto f) {
    constexpr ColorFormat F = decltype(f)::value;
    return withMask(m, [&](auto mk) -> SpanStage {
      constexpr unsigned M = decltype(mk)::value;
      if constexpr (F == ColorFormat::RGBA32F) {
        if (!cb.clampFloat) return &colorWriteStage<F, M, false>;
      }
      return &colorWriteStage<F, M, true>;
    });
  });
}

}  // namespace

bool chainNeedsDepth(const FragmentPlan& frag, const Framebuffer& fb) {
  const auto pixels = static_cast<std::size_t>(std::max(fb.width(), 0)) *
                      static_cast<std::size_t>(std::max(fb.height(), 0));
  return frag.depthTest && fb.depth.bits > 0 && fb.depth.values.size() >= pixels;
}

FragmentChain buildFragmentChain(const FragmentPlan& frag, const Framebuffer& fb,
                                 const ChainOptions& opts) {
  FragmentChain chain;
  if (opts.polygonStipple) chain.add(&polygonStippleStage);
  if (frag.texture.liveUnits) appendTextureStages(chain, frag.texture);
  // GL: with no depth buffer the depth test always passes and nothing is written.
  if (chainNeedsDepth(frag, fb))
    chain.add(frag.depthWrite ? depthStageFor<true>(frag.depthFunc)
                              : depthStageFor<false>(frag.depthFunc));
  if (frag.colorSum) chain.add(&colorSumStage);
  chain.add(colorWriteFor(fb.color, frag.colorMask));
  return chain;
}

}  // namespace softgl::raster
