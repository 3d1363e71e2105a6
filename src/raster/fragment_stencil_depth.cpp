// Stencil and depth tests (GL 1.5 §4.1.5-4.1.6). The stencil operations are
// table look-ups built per plan, so the stages hold no switch on the ops.
#include <algorithm>

#include "raster/fragment_ops_stages.hpp"

namespace softgl::raster {
namespace {

uint8_t* stencilRow(FragmentContext& ctx, const Span& s) {
  return ctx.fb->stencil.values.data() + static_cast<std::ptrdiff_t>(s.y) * ctx.fb->width() + s.x;
}

template <CompareFunc F>
void stencilTestStage(FragmentContext& ctx, Span& s) {
  uint8_t* st = stencilRow(ctx, s);
  const uint8_t mask = ctx.ops->stencil.valueMask;
  const auto ref = static_cast<uint8_t>(ctx.ops->stencil.ref & mask);
  const std::array<uint8_t, 256>& onFail = ctx.stencilUpdate[0];
  for (int i = 0; i < s.count; ++i) {
    if (!s.live[i]) continue;
    if (!compares<F>(ref, static_cast<uint8_t>(st[i] & mask))) {
      st[i] = onFail[st[i]];
      s.live[i] = 0;
    }
  }
}

void stencilPass(FragmentContext& ctx, Span& s) {
  uint8_t* st = stencilRow(ctx, s);
  const std::array<uint8_t, 256>& onPass = ctx.stencilUpdate[2];
  for (int i = 0; i < s.count; ++i)
    if (s.live[i]) st[i] = onPass[st[i]];
}

template <CompareFunc F, bool Write, bool Stencil>
void depthStage(FragmentContext& ctx, Span& s) {
  uint32_t* d =
      ctx.fb->depth.values.data() + static_cast<std::ptrdiff_t>(s.y) * ctx.fb->width() + s.x;
  [[maybe_unused]] uint8_t* st = Stencil ? stencilRow(ctx, s) : nullptr;
  for (int i = 0; i < s.count; ++i) {
    const bool pass = s.live[i] && compares<F>(s.z[i], d[i]);
    if constexpr (Write) {
      if (pass) d[i] = s.z[i];
    }
    if constexpr (Stencil) {
      if (s.live[i]) st[i] = ctx.stencilUpdate[pass ? 2 : 1][st[i]];
    }
    s.live[i] = pass ? 1 : 0;
  }
}

uint8_t applyOp(StencilOp op, uint8_t v, uint8_t ref) {
  switch (op) {
    case StencilOp::Keep:
      return v;
    case StencilOp::Zero:
      return 0;
    case StencilOp::Replace:
      return ref;
    case StencilOp::Incr:
      return v == 255 ? v : static_cast<uint8_t>(v + 1);
    case StencilOp::Decr:
      return v == 0 ? v : static_cast<uint8_t>(v - 1);
    case StencilOp::Invert:
      return static_cast<uint8_t>(~v);
    case StencilOp::IncrWrap:
      return static_cast<uint8_t>(v + 1);
    case StencilOp::DecrWrap:
      return static_cast<uint8_t>(v - 1);
  }
  return v;
}

}  // namespace

void buildStencilUpdate(const StencilPlan& plan, std::array<std::array<uint8_t, 256>, 3>& out) {
  const StencilOp ops[3] = {plan.fail, plan.zfail, plan.zpass};
  const uint8_t wm = plan.writeMask;
  for (std::size_t k = 0; k < 3; ++k) {
    for (unsigned v = 0; v < 256; ++v) {
      const auto old = static_cast<uint8_t>(v);
      const uint8_t updated = applyOp(ops[k], old, plan.ref);
      out[k][v] = static_cast<uint8_t>((old & ~wm) | (updated & wm));
    }
  }
}

SpanStage stencilTestStageFor(CompareFunc func) {
  return withCompareFunc(func,
                         [](auto f) -> SpanStage { return &stencilTestStage<decltype(f)::value>; });
}

SpanStage stencilPassStage() {
  return &stencilPass;
}

SpanStage depthStageFor(CompareFunc func, bool write, bool stencil) {
  return withCompareFunc(func, [&](auto f) -> SpanStage {
    constexpr CompareFunc F = decltype(f)::value;
    if (stencil) return write ? &depthStage<F, true, true> : &depthStage<F, false, true>;
    return write ? &depthStage<F, true, false> : &depthStage<F, false, false>;
  });
}

}  // namespace softgl::raster
