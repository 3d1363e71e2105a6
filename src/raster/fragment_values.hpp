#pragma once
// Depth and varyings of one fragment of a line or point, written into a span
// slot. Lines interpolate between two vertices at parameter t (perspective-
// correct with 1/w unless the plan says linear); points and flat lines use one
// vertex's values.
#include <algorithm>

#include "raster/framebuffer_access.hpp"
#include "raster/span.hpp"

namespace softgl::raster {

struct FragmentValues {
  double z = 0;
  float v[kVaryingCount] = {};
};

struct SegmentInterpolator {
  const Vertex* a;
  const Vertex* b;
  int nv;
  bool flat, perspective;
  double depthOffset;

  void at(double t, FragmentValues& out) const {
    const double za = a->z, zb = b->z;
    out.z = za + t * (zb - za) + depthOffset;
    // Flat shading holds the colours; fog and texture coordinates interpolate.
    const int nFlat = flat ? std::min(nv, static_cast<int>(kFog)) : 0;
    std::copy_n(a->v.begin(), nFlat, out.v);
    if (perspective) {
      const double qa = a->invW, qb = b->invW;
      const double q = qa + t * (qb - qa);
      for (int k = nFlat; k < nv; ++k) {
        const double pa = double{a->v[k]} * qa, pb = double{b->v[k]} * qb;
        out.v[k] = static_cast<float>((pa + t * (pb - pa)) / q);
      }
    } else {
      for (int k = nFlat; k < nv; ++k) {
        const double fa = a->v[k], fb = b->v[k];
        out.v[k] = static_cast<float>(fa + t * (fb - fa));
      }
    }
  }
};

// Writes one fragment's values into span slot i.
inline void putFragment(Span& s, int i, const FragmentValues& f, int nv, bool needZ,
                        uint32_t depthMax) {
  s.live[i] = 1;
  if (needZ) s.z[i] = quantizeDepth(f.z, depthMax);
  for (int k = 0; k < nv; ++k) s.var[k][i] = f.v[k];
}

}  // namespace softgl::raster
