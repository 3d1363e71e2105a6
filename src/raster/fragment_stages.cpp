// The fragment chain in GL 1.5 order (§3.8-4.1): polygon stipple, texturing,
// colour sum, fog, coverage, alpha test, stencil, depth, then per draw buffer
// blending or the logic op, colour mask and write. Dithering has no stage: see
// DESIGN.md ("Fragment operations (as built)").
#include "raster/fragment_stages.hpp"

#include <algorithm>

#include "raster/color_format.hpp"
#include "raster/fragment_ops_stages.hpp"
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
// primary colour and the sum clamped to [0,1].
void colorSumStage(FragmentContext&, Span& s) {
  for (int c = 0; c < 3; ++c) {
    float* primary = s.var[kColorR + c];
    const float* secondary = s.var[kSecondaryR + c];
    for (int i = 0; i < s.count; ++i) primary[i] = std::min(primary[i] + secondary[i], 1.0f);
  }
}

template <ColorFormat F, unsigned Mask, bool Clamp, bool Count>
void colorWriteStage(FragmentContext& ctx, Span& s) {
  uint8_t* p = pixelRow(*ctx.target, s.y) + static_cast<std::ptrdiff_t>(s.x) * bytesPerPixel(F);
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
  if constexpr (Count) ctx.written += n;
}

// All colour channels masked off: fragments still count (and wrote depth).
void countStage(FragmentContext& ctx, Span& s) {
  uint64_t n = 0;
  for (int i = 0; i < s.count; ++i) n += s.live[i];
  ctx.written += n;
}

// The effective colour mask for a buffer: 0 when nothing is stored.
unsigned writeMaskFor(const ColorBuffer& cb, const std::array<bool, 4>& mask) {
  unsigned m = 0;
  for (unsigned i = 0; i < 4; ++i)
    if (mask[i]) m |= 1u << i;
  // Channels the format does not store are not worth a masked path.
  if (cb.alphaBits() == 0) m |= 8u;
  if ((m & 7u) == 0 && cb.alphaBits() == 0) m = 0;
  return cb.base == nullptr ? 0u : m;
}

// `count`: this write counts the fragments (the first draw buffer's).
template <bool Count>
SpanStage colorWriteFor(const ColorBuffer& cb, unsigned m) {
  return withFormat(cb.format, [&](auto f) {
    constexpr ColorFormat F = decltype(f)::value;
    return withMask(m, [&](auto mk) -> SpanStage {
      constexpr unsigned M = decltype(mk)::value;
      if constexpr (F == ColorFormat::RGBA32F) {
        if (!cb.clampFloat) return &colorWriteStage<F, M, false, Count>;
      }
      return &colorWriteStage<F, M, true, Count>;
    });
  });
}

// GL_FRONT_AND_BACK: blending and the logic op run once per buffer on the
// same incoming colour, kept aside while the front buffer is written.
void frontOfTwo(FragmentContext& ctx, Span& s) {
  for (int c = 0; c < 4; ++c) std::copy_n(s.var[kColorR + c], s.count, s.savedColor[c]);
  ctx.target = &ctx.fb->color;
}

void backOfTwo(FragmentContext& ctx, Span& s) {
  for (int c = 0; c < 4; ++c) std::copy_n(s.savedColor[c], s.count, s.var[kColorR + c]);
  ctx.target = &ctx.fb->back;
}

// Blending, logic op and write for one colour buffer.
template <bool Count>
void appendColorStages(FragmentChain& chain, const FragmentPlan& frag, const ColorBuffer& cb,
                       unsigned mask) {
  const FragmentOpsPlan& ops = frag.ops;
  if (ops.logicOpEnabled) {
    if (const SpanStage logic = logicOpStageFor(cb.format, ops.logicOp)) chain.add(logic);
  } else if (ops.blend.enabled) {
    chain.add(blendStageFor(cb.format, ops.blend.equation));
  }
  chain.add(colorWriteFor<Count>(cb, mask));
}

}  // namespace

bool chainNeedsDepth(const FragmentPlan& frag, const Framebuffer& fb) {
  const auto pixels = static_cast<std::size_t>(std::max(fb.width(), 0)) *
                      static_cast<std::size_t>(std::max(fb.height(), 0));
  return frag.depthTest && fb.depth.bits > 0 && fb.depth.values.size() >= pixels;
}

bool chainNeedsStencil(const FragmentPlan& frag, const Framebuffer& fb) {
  const auto pixels = static_cast<std::size_t>(std::max(fb.width(), 0)) *
                      static_cast<std::size_t>(std::max(fb.height(), 0));
  return frag.ops.stencil.enabled && fb.stencil.bits > 0 && fb.stencil.values.size() >= pixels;
}

const ColorBuffer* firstDrawBuffer(const FragmentPlan& frag, const Framebuffer& fb) {
  if (frag.ops.drawBuffers & kDrawFront) return &fb.color;
  if ((frag.ops.drawBuffers & kDrawBack) && fb.back.base != nullptr) return &fb.back;
  return nullptr;
}

FragmentChain buildFragmentChain(const FragmentPlan& frag, const Framebuffer& fb,
                                 const ChainOptions& opts) {
  const FragmentOpsPlan& ops = frag.ops;
  FragmentChain chain;
  if (opts.polygonStipple) chain.add(&polygonStippleStage);
  if (frag.texture.liveUnits) appendTextureStages(chain, frag.texture);
  if (frag.colorSum) chain.add(&colorSumStage);
  if (ops.fog.enabled) {
    FogStagePlan fog = ops.fog;
    fog.perVertex = fog.perVertex && !opts.fogFromCoordinate;
    chain.add(fogStageFor(fog));
  }
  if (opts.coverage) chain.add(coverageStage());
  if (ops.alpha.enabled) chain.add(alphaTestStageFor(ops.alpha.func));
  const bool stencil = chainNeedsStencil(frag, fb);
  if (stencil) chain.add(stencilTestStageFor(ops.stencil.func));
  // GL: with no depth buffer the depth test always passes and nothing is written.
  if (chainNeedsDepth(frag, fb))
    chain.add(depthStageFor(frag.depthFunc, frag.depthWrite, stencil));
  else if (stencil)
    chain.add(stencilPassStage());

  const ColorBuffer* first = firstDrawBuffer(frag, fb);
  const unsigned mask = first ? writeMaskFor(*first, frag.colorMask) : 0u;
  if (mask == 0) {
    chain.add(&countStage);  // nothing to store: skip blending and the logic op
  } else if ((ops.drawBuffers & kDrawFrontAndBack) == kDrawFrontAndBack &&
             fb.back.base != nullptr) {
    chain.add(&frontOfTwo);
    appendColorStages<true>(chain, frag, fb.color, mask);
    chain.add(&backOfTwo);
    appendColorStages<false>(chain, frag, fb.back, writeMaskFor(fb.back, frag.colorMask));
  } else {
    appendColorStages<true>(chain, frag, *first, mask);
  }
  return chain;
}

}  // namespace softgl::raster
