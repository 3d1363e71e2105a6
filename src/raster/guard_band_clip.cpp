// Window-space Sutherland-Hodgman clip against the guard-band square.
#include "raster/guard_band_clip.hpp"

#include <algorithm>

namespace softgl::raster {
namespace {

// Point on segment p->q where the coordinate `axis` equals `bound`. The
// endpoints are put in a canonical order first, so that two triangles
// sharing the edge get bit-identical new vertices.
Vertex intersect(const Vertex& p, const Vertex& q, int axis, double bound, bool perspective,
                 int nv) {
  const bool swap = p.x > q.x || (p.x == q.x && p.y > q.y);
  const Vertex& s = swap ? q : p;
  const Vertex& e = swap ? p : q;
  const double s0 = axis == 0 ? s.x : s.y, e0 = axis == 0 ? e.x : e.y;
  const double t = (bound - s0) / (e0 - s0);
  auto lerp = [t](double u, double v) { return u + t * (v - u); };
  Vertex r;
  r.x = axis == 0 ? static_cast<float>(bound) : static_cast<float>(lerp(s.x, e.x));
  r.y = axis == 1 ? static_cast<float>(bound) : static_cast<float>(lerp(s.y, e.y));
  r.z = static_cast<float>(lerp(s.z, e.z));
  const double qs = s.invW, qe = e.invW, qr = lerp(qs, qe);
  r.invW = static_cast<float>(qr);
  for (int k = 0; k < nv; ++k) {
    const double vs = s.v[k], ve = e.v[k];
    r.v[k] = static_cast<float>(perspective ? lerp(vs * qs, ve * qe) / qr : lerp(vs, ve));
  }
  return r;
}

}  // namespace

int clipToGuardBand(const Vertex& a, const Vertex& b, const Vertex& c, double limit,
                    bool perspective, int varyingCount, Vertex out[kGuardClipMaxVertices]) {
  Vertex buf[2][kGuardClipMaxVertices];
  int n = 3;
  buf[0][0] = a;
  buf[0][1] = b;
  buf[0][2] = c;
  int cur = 0;
  for (int plane = 0; plane < 4 && n > 0; ++plane) {
    const int axis = plane / 2;
    const double sign = (plane % 2) ? -1.0 : 1.0;  // keep sign * coord <= limit
    const Vertex* in = buf[cur];
    Vertex* o = buf[cur ^ 1];
    int m = 0;
    for (int i = 0; i < n; ++i) {
      const Vertex& p = in[i];
      const Vertex& q = in[(i + 1) % n];
      const double pc = sign * double{axis == 0 ? p.x : p.y};
      const double qc = sign * double{axis == 0 ? q.x : q.y};
      const bool pin = pc <= limit, qin = qc <= limit;
      if (pin) o[m++] = p;
      if (pin != qin && m < kGuardClipMaxVertices)
        o[m++] = intersect(p, q, axis, sign * limit, perspective, varyingCount);
    }
    n = m;
    cur ^= 1;
  }
  std::copy_n(buf[cur], n, out);
  return n >= 3 ? n : 0;
}

}  // namespace softgl::raster
