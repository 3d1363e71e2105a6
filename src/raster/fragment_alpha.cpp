// Antialiasing application (GL 1.5 §3.12: alpha times the coverage) and the
// alpha test (§4.1.4), which reads the alpha the coverage produced.
#include "raster/color_format.hpp"
#include "raster/fragment_ops_stages.hpp"

namespace softgl::raster {
namespace {

void coverage(FragmentContext&, Span& s) {
  float* a = s.var[kColorA];
  for (int i = 0; i < s.count; ++i) a[i] *= s.coverage[i];
}

// The fragment's alpha is compared as the clamped value the colour buffer
// would receive (GL 1.5 §2.14.9 clamps colours before rasterization).
template <CompareFunc F>
void alphaTest(FragmentContext& ctx, Span& s) {
  const float ref = ctx.ops->alpha.ref;
  const float* a = s.var[kColorA];
  for (int i = 0; i < s.count; ++i)
    s.live[i] = static_cast<uint8_t>(s.live[i] & (compares<F>(clamp01(a[i]), ref) ? 1 : 0));
}

}  // namespace

SpanStage coverageStage() {
  return &coverage;
}

SpanStage alphaTestStageFor(CompareFunc func) {
  return withCompareFunc(func, [](auto f) -> SpanStage { return &alphaTest<decltype(f)::value>; });
}

}  // namespace softgl::raster
