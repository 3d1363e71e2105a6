#pragma once
// Turns a plan's filters and wrap modes into the sampleSpan instance for one
// target (used by the texture_sampling_<target>.cpp files).
#include "raster/texture_sampler_core.hpp"

namespace softgl::raster::sampling {

template <TexTarget T>
WrapSel wrapSelOf(const SamplerPlan& p) {
  const int n = T == TexTarget::Cube ? 2 : dimsOf(T);
  for (int a = 1; a < n; ++a)
    if (p.wrap[static_cast<std::size_t>(a)] != p.wrap[0]) return WrapSel::Mixed;
  return static_cast<WrapSel>(p.wrap[0]);
}

template <TexTarget T, TexFilter Min, TexFilter Mag, bool Depth>
SampleFn withWrap(WrapSel w) {
  switch (w) {
    case WrapSel::Repeat:
      return &sampleSpan<T, Min, Mag, WrapSel::Repeat, Depth>;
    case WrapSel::Clamp:
      return &sampleSpan<T, Min, Mag, WrapSel::Clamp, Depth>;
    case WrapSel::ClampToEdge:
      return &sampleSpan<T, Min, Mag, WrapSel::ClampToEdge, Depth>;
    case WrapSel::ClampToBorder:
      return &sampleSpan<T, Min, Mag, WrapSel::ClampToBorder, Depth>;
    case WrapSel::MirroredRepeat:
      return &sampleSpan<T, Min, Mag, WrapSel::MirroredRepeat, Depth>;
    case WrapSel::Mixed:
      break;
  }
  return &sampleSpan<T, Min, Mag, WrapSel::Mixed, Depth>;
}

template <TexTarget T, TexFilter Min, bool Depth>
SampleFn withMag(const SamplerPlan& p) {
  const WrapSel w = wrapSelOf<T>(p);
  return p.magFilter == TexFilter::Linear ? withWrap<T, Min, TexFilter::Linear, Depth>(w)
                                          : withWrap<T, Min, TexFilter::Nearest, Depth>(w);
}

template <TexTarget T, bool Depth>
SampleFn withFilters(const SamplerPlan& p) {
  switch (p.minFilter) {
    case TexFilter::Nearest:
      return withMag<T, TexFilter::Nearest, Depth>(p);
    case TexFilter::Linear:
      return withMag<T, TexFilter::Linear, Depth>(p);
    case TexFilter::NearestMipmapNearest:
      return withMag<T, TexFilter::NearestMipmapNearest, Depth>(p);
    case TexFilter::LinearMipmapNearest:
      return withMag<T, TexFilter::LinearMipmapNearest, Depth>(p);
    case TexFilter::NearestMipmapLinear:
      return withMag<T, TexFilter::NearestMipmapLinear, Depth>(p);
    case TexFilter::LinearMipmapLinear:
      break;
  }
  return withMag<T, TexFilter::LinearMipmapLinear, Depth>(p);
}

}  // namespace softgl::raster::sampling
