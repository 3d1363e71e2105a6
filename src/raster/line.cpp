// Non-antialiased lines, GL 1.5 §3.4: the diamond-exit rule, wide lines as
// columns (rows) of w fragments on the segment offset by -(w-1)/2 in the minor
// direction, line stipple with a counter that runs on across segments.
//
// In major/minor coordinates (u, v), with |dv/du| <= 1, a segment crosses the
// diamond of a pixel iff it crosses the diamond's minor-axis diagonal, i.e.
// the column centre u = c + 1/2 at minor coordinate v with r = ceil(v) - 1. So
// the fragments are: one per column centre in [ua, ub) (half-open in the
// direction of travel), plus the pixel whose diamond holds pa if its centre
// lies behind pa, minus the pixel whose diamond holds pb.
#include <algorithm>
#include <cmath>

#include "raster/fragment_values.hpp"
#include "raster/rasterizer.hpp"

namespace softgl::raster {
namespace {

bool inDiamond(double pu, double pv, double c, double r) {
  return std::fabs(pu - (c + 0.5)) + std::fabs(pv - (r + 0.5)) < 0.5;
}

// Pixel index from a coordinate that may be far outside the clip rectangle.
double clampIndex(double v) {
  return v < -1e9 ? -1e9 : (v > 1e9 ? 1e9 : v);
}

struct LineFragment {
  int c, r;  // major, minor pixel index of the width-1 fragment
  FragmentValues f;
};

}  // namespace

void Rasterizer::line(const Vertex& a, const Vertex& b, float depthOffset) {
  if (st_.fb == nullptr || st_.clip.w <= 0 || st_.clip.h <= 0) return;
  if (!finiteVertex(a) || !finiteVertex(b) || !std::isfinite(depthOffset)) return;
  flushIfBinned();
  const double dx = double{b.x} - double{a.x}, dy = double{b.y} - double{a.y};
  if (dx == 0 && dy == 0) return;
  if (st_.prim.lineSmooth) return smoothLine(a, b, depthOffset);
  const float wf = std::isfinite(st_.prim.lineWidth) ? st_.prim.lineWidth : 1.0f;
  const int width = std::clamp(static_cast<int>(std::nearbyint(wf)), 1, 4096);
  const bool xMajor = std::fabs(dx) >= std::fabs(dy);
  const double shift = (width - 1) * 0.5;
  const double ua = xMajor ? a.x : a.y, ub = xMajor ? b.x : b.y;
  const double va = double{xMajor ? a.y : a.x} - shift, vb = double{xMajor ? b.y : b.x} - shift;
  const double du = ub - ua, dv = vb - va, len2 = du * du + dv * dv;
  const double slope = dv / du;
  const int dir = du > 0 ? 1 : -1;
  // Clip rectangle in major (m) and minor (n) pixel indices, inclusive.
  const int m0 = xMajor ? st_.clip.x : st_.clip.y, m1 = m0 + (xMajor ? st_.clip.w : st_.clip.h) - 1;
  const int n0 = xMajor ? st_.clip.y : st_.clip.x, n1 = n0 + (xMajor ? st_.clip.h : st_.clip.w) - 1;

  const SegmentInterpolator interp{
      &a, &b, st_.varyings, st_.prim.flatShade, st_.prim.perspective, depthOffset};
  if (st_.texLive) {
    // GL 1.5 §3.8.8 for lines: rho = |(du, dv, dw)| / l along the segment.
    TexDerivatives& d = span_.texDeriv;
    d = TexDerivatives{};
    const double len = std::sqrt(dx * dx + dy * dy);
    for (int k = kTexCoord0; k < st_.varyings; ++k)
      d.dx[static_cast<std::size_t>(k - kTexCoord0)] =
          static_cast<float>((double{b.v[k]} - double{a.v[k]}) / len);
  }
  const int period = 16 * std::clamp(st_.prim.lineStippleFactor, 1, 256);
  const bool stipple = st_.prim.lineStipple;
  const int factor = period / 16;
  const unsigned pattern = st_.prim.lineStipplePattern;

  LineFragment buf[Span::kMax];
  int count = 0;
  Span& s = span_;
  auto flush = [&] {
    if (xMajor) {
      // Runs of fragments on one row with adjacent columns form spans.
      for (int i0 = 0; i0 < count;) {
        int i1 = i0, step = 0;
        while (i1 + 1 < count && buf[i1 + 1].r == buf[i0].r) {
          const int d = buf[i1 + 1].c - buf[i1].c;
          if ((d != 1 && d != -1) || (step != 0 && d != step)) break;
          step = d;
          ++i1;
        }
        const int cl = std::max(std::min(buf[i0].c, buf[i1].c), m0);
        const int cr = std::min(std::max(buf[i0].c, buf[i1].c), m1);
        for (int k = 0; k < width && cl <= cr; ++k) {
          const int row = buf[i0].r + k;
          if (row < n0 || row > n1) continue;
          s.x = cl;
          s.y = row;
          s.count = cr - cl + 1;
          for (int i = i0; i <= i1; ++i)
            if (buf[i].c >= cl && buf[i].c <= cr)
              putFragment(s, buf[i].c - cl, buf[i].f, st_.varyings, st_.needZ, st_.depthMax);
          runSpan(st_.lineChain);
        }
        i0 = i1 + 1;
      }
    } else {
      for (int i = 0; i < count; ++i) {
        const int xl = std::max(buf[i].r, n0), xr = std::min(buf[i].r + width - 1, n1);
        if (xl > xr) continue;
        s.x = xl;
        s.y = buf[i].c;
        s.count = xr - xl + 1;
        for (int j = 0; j < s.count; ++j)
          putFragment(s, j, buf[i].f, st_.varyings, st_.needZ, st_.depthMax);
        runSpan(st_.lineChain);
      }
    }
    count = 0;
  };
  // Counts the fragment against the stipple; buffers it if its bit is set.
  auto produce = [&](int c, int r) {
    bool live = true;
    if (stipple) {
      live = (pattern >> ((stippleCounter_ / factor) & 15)) & 1u;
      stippleCounter_ = (stippleCounter_ + 1) % period;
    }
    if (!live) return;
    const bool inside = c >= m0 && c <= m1 && r + width - 1 >= n0 && r <= n1;
    if (!inside) return;
    LineFragment& lf = buf[count];
    lf.c = c;
    lf.r = r;
    const double t = ((c + 0.5 - ua) * du + (r + 0.5 - va) * dv) / len2;
    interp.at(std::clamp(t, 0.0, 1.0), lf.f);
    if (++count == Span::kMax) flush();
  };
  auto skip = [&](double n) {
    if (stipple && n > 0)
      stippleCounter_ = static_cast<int>(std::fmod(stippleCounter_ + std::fmod(n, period), period));
  };
  auto rowAt = [&](double c) {
    // A centre line exactly between two pixels picks the lower one (as llvmpipe).
    return static_cast<int>(clampIndex(std::ceil(va + (c + 0.5 - ua) * slope) - 1));
  };

  // Column centres crossed, in the order of travel: [cFirst .. cLast] step dir.
  const double cFirst = dir > 0 ? std::ceil(ua - 0.5) : std::floor(ua - 0.5);
  const double cLast = dir > 0 ? std::ceil(ub - 0.5) - 1 : std::floor(ub - 0.5) + 1;
  const double total = (cLast - cFirst) * dir + 1;  // may be <= 0

  // The pixel whose diamond holds pa, if the walk does not reach its centre.
  const double cA = std::floor(ua), rA = std::floor(va);
  if ((cA + 0.5 - ua) * dir < 0 && inDiamond(ua, va, cA, rA) && !inDiamond(ub, vb, cA, rA))
    produce(static_cast<int>(clampIndex(cA)), static_cast<int>(clampIndex(rA)));

  if (total > 0) {
    const bool lastExcluded = inDiamond(ub, vb, cLast, rowAt(cLast));
    // Walk only the columns inside the clip rectangle; the others still count
    // for the stipple.
    const double dm0 = m0, dm1 = m1;
    const double lo = dir > 0 ? std::max(cFirst, dm0) : std::max(cLast, dm0);
    const double hi = dir > 0 ? std::min(cLast, dm1) : std::min(cFirst, dm1);
    if (lo > hi) {
      skip(total - (lastExcluded ? 1 : 0));
    } else {
      const double start = dir > 0 ? lo : hi, end = dir > 0 ? hi : lo;
      skip((start - cFirst) * dir);
      for (int c = static_cast<int>(start);; c += dir) {
        if (!(lastExcluded && c == cLast)) produce(c, rowAt(c));
        if (c == static_cast<int>(end)) break;
      }
      skip((cLast - end) * dir - (lastExcluded && end != cLast ? 1 : 0));
    }
  }
  flush();
}

// Antialiased lines (GL 1.5 §3.4.4): the rectangle of the line's width
// (not rounded) centred on the segment, from a to b. A pixel's coverage is
// approximated by how far its centre lies inside, per axis of the rectangle:
// clamp(w/2 + 1/2 - |across|) * clamp(along + 1/2) * clamp(length - along + 1/2).
// The stipple is applied by the distance along the segment; the counter then
// runs on by the segment's length.
void Rasterizer::smoothLine(const Vertex& a, const Vertex& b, float depthOffset) {
  const double ax = a.x, ay = a.y;
  const double dx = double{b.x} - ax, dy = double{b.y} - ay;
  const double len = std::sqrt(dx * dx + dy * dy);
  if (!(len > 0) || !std::isfinite(len)) return;
  const double ux = dx / len, uy = dy / len;
  const double wf = std::isfinite(st_.prim.lineWidth) ? st_.prim.lineWidth : 1.0f;
  const double hw = std::clamp(wf, 0.0, 4096.0) * 0.5;
  const double reach = hw + 1.0;
  const double cx0 = st_.clip.x, cy0 = st_.clip.y;
  const double xl = std::max(std::floor(std::min(ax, double{b.x}) - reach), cx0);
  const double xr = std::min(std::ceil(std::max(ax, double{b.x}) + reach), cx0 + st_.clip.w - 1);
  const double yl = std::max(std::floor(std::min(ay, double{b.y}) - reach), cy0);
  const double yr = std::min(std::ceil(std::max(ay, double{b.y}) + reach), cy0 + st_.clip.h - 1);
  const SegmentInterpolator interp{
      &a, &b, st_.varyings, st_.prim.flatShade, st_.prim.perspective, depthOffset};
  const int factor = std::clamp(st_.prim.lineStippleFactor, 1, 256);
  const unsigned pattern = st_.prim.lineStipplePattern;
  const int start = stippleCounter_;
  if (st_.prim.lineStipple)
    stippleCounter_ = static_cast<int>(std::fmod(start + std::ceil(len), 16.0 * factor));
  if (xl > xr || yl > yr) return;
  FragmentValues f;
  Span& s = span_;
  for (int y = static_cast<int>(yl); y <= static_cast<int>(yr); ++y) {
    for (int x = static_cast<int>(xl); x <= static_cast<int>(xr); x += Span::kMax) {
      s.x = x;
      s.y = y;
      s.count = std::min(Span::kMax, static_cast<int>(xr) - x + 1);
      for (int i = 0; i < s.count; ++i) {
        const double px = x + i + 0.5 - ax, py = y + 0.5 - ay;
        const double along = px * ux + py * uy, across = std::fabs(px * uy - py * ux);
        double c = std::clamp(hw + 0.5 - across, 0.0, 1.0) * std::clamp(along + 0.5, 0.0, 1.0) *
                   std::clamp(len - along + 0.5, 0.0, 1.0);
        if (st_.prim.lineStipple && c > 0) {
          const double n = std::floor(std::clamp(along, 0.0, len)) + start;
          const auto bit = static_cast<int>(std::fmod(n / factor, 16.0));
          if (!((pattern >> bit) & 1u)) c = 0;
        }
        interp.at(std::clamp(along / len, 0.0, 1.0), f);
        putFragment(s, i, f, st_.varyings, st_.needZ, st_.depthMax);
        s.live[i] = c > 0.0 ? 1 : 0;
        s.coverage[i] = static_cast<float>(c);
      }
      runSpan(st_.lineChain);
    }
  }
}

}  // namespace softgl::raster
