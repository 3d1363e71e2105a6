#include "pipeline/clipper.hpp"

#include "pipeline/shaded_vertices.hpp"
#include "pipeline/vertex_transform.hpp"

namespace softgl::pipeline {

namespace {

double planeDistance(const ClipVertex& v, int plane) {
  if (plane < kFrustumPlaneCount) return frustumDistance(v.clip, plane);
  return v.userDist[std::size_t(plane - kOutUserShift)];
}

// from + t * (to - from), for every interpolated attribute.
ClipVertex lerp(const ClipVertex& from, const ClipVertex& to, double t) {
  ClipVertex r;
  r.clip = from.clip + t * (to.clip - from.clip);
  for (std::size_t k = 0; k < r.userDist.size(); ++k)
    r.userDist[k] = from.userDist[k] + t * (to.userDist[k] - from.userDist[k]);
  const auto tf = float(t);
  for (std::size_t k = 0; k < r.v.size(); ++k) r.v[k] = from.v[k] + tf * (to.v[k] - from.v[k]);
  r.backColor = from.backColor + tf * (to.backColor - from.backColor);
  r.backSecondary = from.backSecondary + tf * (to.backSecondary - from.backSecondary);
  r.edge = from.edge;
  return r;
}

// Puts a new vertex exactly on a view-volume plane, so that rounding in the
// interpolation cannot leave it a hair outside (|ndc| <= 1 after the divide).
void snapToPlane(ClipVertex& v, int plane) {
  switch (plane) {
    case 0:
      v.clip.x = -v.clip.w;
      break;
    case 1:
      v.clip.x = v.clip.w;
      break;
    case 2:
      v.clip.y = -v.clip.w;
      break;
    case 3:
      v.clip.y = v.clip.w;
      break;
    case 4:
      v.clip.z = -v.clip.w;
      break;
    case 5:
      v.clip.z = v.clip.w;
      break;
    case 6:
      v.clip.w = kMinClipW;
      break;
    default:
      break;  // user planes: nothing to snap
  }
}

// The point where the segment inside->outside crosses the plane. Always
// interpolated from the inside vertex, so an edge shared by two polygons is
// cut at bit-identical points whichever way each polygon walks it.
ClipVertex intersect(const ClipVertex& inside, double dIn, const ClipVertex& outside, double dOut,
                     int plane) {
  ClipVertex r = lerp(inside, outside, dIn / (dIn - dOut));
  snapToPlane(r, plane);
  return r;
}

void clipAgainstPlane(const std::vector<ClipVertex>& in, std::vector<ClipVertex>& out, int plane) {
  out.clear();
  const std::size_t n = in.size();
  const bool userPlane = plane >= kOutUserShift;
  for (std::size_t i = 0; i < n; ++i) {
    const ClipVertex& cur = in[i];
    const ClipVertex& next = in[(i + 1) % n];
    const double dc = planeDistance(cur, plane);
    const double dn = planeDistance(next, plane);
    const bool curIn = dc >= 0, nextIn = dn >= 0;
    if (curIn) out.push_back(cur);
    if (curIn && !nextIn) {
      ClipVertex x = intersect(cur, dc, next, dn, plane);
      x.edge = userPlane;  // the new edge runs along the clip plane
      out.push_back(x);
    } else if (!curIn && nextIn) {
      ClipVertex x = intersect(next, dn, cur, dc, plane);
      x.edge = cur.edge;  // the rest of the original edge cur->next
      out.push_back(x);
    }
  }
}

}  // namespace

void clipPolygon(std::vector<ClipVertex>& poly, std::vector<ClipVertex>& scratch, uint16_t mask) {
  for (int plane = 0; plane < kOutUserShift + 6 && poly.size() >= 3; ++plane) {
    if (!(mask & (1u << plane))) continue;
    clipAgainstPlane(poly, scratch, plane);
    poly.swap(scratch);
  }
  if (poly.size() < 3) poly.clear();
}

bool clipLine(ClipVertex& a, ClipVertex& b, uint16_t mask) {
  double t0 = 0.0, t1 = 1.0;
  int plane0 = -1, plane1 = -1;
  for (int plane = 0; plane < kOutUserShift + 6; ++plane) {
    if (!(mask & (1u << plane))) continue;
    const double da = planeDistance(a, plane), db = planeDistance(b, plane);
    if (da < 0 && db < 0) return false;
    if (da < 0) {
      const double t = da / (da - db);
      if (t > t0) t0 = t, plane0 = plane;
    } else if (db < 0) {
      const double t = da / (da - db);
      if (t < t1) t1 = t, plane1 = plane;
    }
  }
  // Equal parameters are kept: at huge magnitudes (1e38 +- 1 == 1e38) both
  // crossings round to the same t, and snapping separates the endpoints.
  if (t0 > t1) return false;
  const ClipVertex origA = a;
  if (plane0 >= 0) {
    a = lerp(origA, b, t0);
    snapToPlane(a, plane0);
  }
  if (plane1 >= 0) {
    b = lerp(origA, b, t1);
    snapToPlane(b, plane1);
  }
  return true;
}

}  // namespace softgl::pipeline
