#pragma once
// The span stages of the fragment operations, one file each; the chain
// builder (fragment_stages.cpp) picks the template instance for the plan.
#include <array>

#include "raster/fragment_ops_plan.hpp"
#include "raster/span.hpp"

namespace softgl::raster {

// a F b for the comparison functions of depth, stencil and alpha tests.
template <CompareFunc F, class T>
inline bool compares(T a, T b) {
  if constexpr (F == CompareFunc::Never) return false;
  if constexpr (F == CompareFunc::Less) return a < b;
  if constexpr (F == CompareFunc::Equal) return a == b;
  if constexpr (F == CompareFunc::LEqual) return a <= b;
  if constexpr (F == CompareFunc::Greater) return a > b;
  if constexpr (F == CompareFunc::NotEqual) return a != b;
  if constexpr (F == CompareFunc::GEqual) return a >= b;
  return true;
}

// Returns fn(std::integral_constant<CompareFunc, F>{}) for the runtime f.
template <class Fn>
auto withCompareFunc(CompareFunc f, Fn&& fn) {
  using C = CompareFunc;
  switch (f) {
    case C::Never:
      return fn(std::integral_constant<C, C::Never>{});
    case C::Less:
      return fn(std::integral_constant<C, C::Less>{});
    case C::Equal:
      return fn(std::integral_constant<C, C::Equal>{});
    case C::LEqual:
      return fn(std::integral_constant<C, C::LEqual>{});
    case C::Greater:
      return fn(std::integral_constant<C, C::Greater>{});
    case C::NotEqual:
      return fn(std::integral_constant<C, C::NotEqual>{});
    case C::GEqual:
      return fn(std::integral_constant<C, C::GEqual>{});
    case C::Always:
      break;
  }
  return fn(std::integral_constant<C, C::Always>{});
}

SpanStage fogStageFor(const FogStagePlan& fog);
SpanStage coverageStage();  // alpha *= Span::coverage (smooth primitives)
SpanStage alphaTestStageFor(CompareFunc func);

// Stencil test (fail op applied, failing fragments killed); the depth stage
// (with `stencil`) then applies the zfail/zpass ops; without a depth stage
// stencilPassStage() applies zpass.
SpanStage stencilTestStageFor(CompareFunc func);
SpanStage stencilPassStage();
SpanStage depthStageFor(CompareFunc func, bool write, bool stencil);
// FragmentContext::stencilUpdate for the plan.
void buildStencilUpdate(const StencilPlan& plan, std::array<std::array<uint8_t, 256>, 3>& out);

SpanStage blendStageFor(ColorFormat format, BlendEquation eq);
// Null where the format has no logic op (floating-point buffers).
SpanStage logicOpStageFor(ColorFormat format, LogicOp op);

}  // namespace softgl::raster
