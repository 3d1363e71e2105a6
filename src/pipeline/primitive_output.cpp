#include "pipeline/primitive_output.hpp"

#include <cmath>

#include "pipeline/vertex_transform.hpp"

namespace softgl::pipeline {

namespace {

constexpr int kColorSlots = raster::kSecondaryB + 1;  // primary RGBA + secondary RGB

// Twice the signed window-space area of the polygon (GL 1.5 eq. 2.6).
double windowArea2(const ShadedVertices& sv, const uint32_t* idx, uint32_t n) {
  const auto edge = [&sv, idx](uint32_t j, uint32_t k) {
    const raster::Vertex& p = sv.win[idx[j]];
    const raster::Vertex& q = sv.win[idx[k]];
    return double(p.x) * double(q.y) - double(q.x) * double(p.y);
  };
  double a = 0;
#pragma GCC unroll 3
  for (uint32_t k = 0; k < n; ++k) a += edge(k, k + 1 < n ? k + 1 : 0);
  return a;
}

// The same sign for a polygon that needs clipping, computed before the divide:
// det[(x,y,w)_0; (x,y,w)_i; (x,y,w)_i+1] summed over a fan has the sign of the
// window area of the visible (w > 0) part, whatever the signs of the w.
double homogeneousArea(const ShadedVertices& sv, const uint32_t* idx, uint32_t n) {
  const glm::dvec4 h0 = sv.clip(idx[0]);
  const glm::dvec3 p0(h0.x, h0.y, h0.w);
  double a = 0;
  for (uint32_t k = 1; k + 1 < n; ++k) {
    const glm::dvec4 h1 = sv.clip(idx[k]);
    const glm::dvec4 h2 = sv.clip(idx[k + 1]);
    a += glm::dot(p0, glm::cross(glm::dvec3(h1.x, h1.y, h1.w), glm::dvec3(h2.x, h2.y, h2.w)));
  }
  return a;
}

bool usableInvW(float x) {
  return x >= 1e-30f && x <= 1e30f;
}

}  // namespace

float polygonOffset(const raster::Vertex* v, std::size_t n, float factor, float units,
                    int depthBits) {
  // Newell's normal of the window-space polygon gives its plane z(x, y).
  double nx = 0, ny = 0, nz = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const raster::Vertex& p = v[i];
    const raster::Vertex& q = v[(i + 1) % n];
    nx += (double(p.y) - double(q.y)) * (double(p.z) + double(q.z));
    ny += (double(p.z) - double(q.z)) * (double(p.x) + double(q.x));
    nz += (double(p.x) - double(q.x)) * (double(p.y) + double(q.y));
  }
  double m = 0;
  if (nz != 0) {
    m = std::fmax(std::fabs(nx / nz), std::fabs(ny / nz));
    if (!std::isfinite(m)) m = 0;  // edge-on polygon: it covers no area anyway
  }
  const double r = std::ldexp(1.0, -(depthBits > 0 ? depthBits : 24));
  return float(m * double(factor) + r * double(units));
}

void fixInvW(raster::Vertex* v, const double* w, std::size_t n) {
  bool ok = true;
  for (std::size_t k = 0; k < n; ++k) ok = ok && usableInvW(v[k].invW);
  if (ok) return;
  double maxInv = 0;
  for (std::size_t k = 0; k < n; ++k) maxInv = std::fmax(maxInv, 1.0 / w[k]);
  // Ratios beyond float's range are floored: such a vertex has no weight
  // next to the others anyway, and invW stays positive.
  for (std::size_t k = 0; k < n; ++k) v[k].invW = std::fmax(float((1.0 / w[k]) / maxInv), 1e-30f);
}

void PrimitiveOutput::loadWindow(uint32_t i, bool back, raster::Vertex& v) const {
  v = sv_.win[i];
  if (!back) return;
  const LitColor& c = sv_.lit.face[1][i];
  setColors(v, c.primary, glm::vec3(c.secondary));
}

void PrimitiveOutput::applyFlat(raster::Vertex& v, uint32_t provoking, bool back) const {
  raster::Vertex p;
  loadWindow(provoking, back, p);
  for (int k = 0; k < kColorSlots; ++k) v.v[std::size_t(k)] = p.v[std::size_t(k)];
}

void PrimitiveOutput::loadClipVertex(uint32_t i, bool edge, ClipVertex& cv) const {
  cv.clip = sv_.clip(i);
  if (plan_.clipPlaneMask != 0)
    cv.userDist = sv_.userDist[i];
  else
    cv.userDist.fill(0.0);
  cv.v = sv_.win[i].v;
  if (sv_.twoSided) {
    cv.backColor = sv_.lit.face[1][i].primary;
    cv.backSecondary = glm::vec3(sv_.lit.face[1][i].secondary);
  } else {
    cv.backColor = glm::vec4(0.0f);
    cv.backSecondary = glm::vec3(0.0f);
  }
  cv.edge = edge;
}

void PrimitiveOutput::clipToWindow(bool back) {
  s_.win.clear();
  s_.w.clear();
  s_.edge.clear();
  for (const ClipVertex& cv : s_.poly) {
    raster::Vertex v;
    v.v = cv.v;
    if (back) setColors(v, cv.backColor, cv.backSecondary);
    toWindow(plan_, cv.clip, v);
    s_.win.push_back(v);
    s_.w.push_back(cv.clip.w);
    s_.edge.push_back(cv.edge ? 1 : 0);
  }
}

float PrimitiveOutput::offsetFor(const raster::Vertex* v, std::size_t n) const {
  return polygonOffset(v, n, plan_.offsetFactor, plan_.offsetUnits, plan_.depthBits);
}

void PrimitiveOutput::polygon(const uint32_t* idx, const PolygonRef& p) {
  if (p.count == 3)
    polygonOf<3>(idx, p);
  else
    polygonOf<0>(idx, p);
}

template <uint32_t kCount>
void PrimitiveOutput::polygonOf(const uint32_t* idx, const PolygonRef& p) {
  const uint32_t count = kCount != 0 ? kCount : p.count;
  uint16_t orCode = 0, andCode = 0xFFFF;
#pragma GCC unroll 3
  for (uint32_t k = 0; k < count; ++k) {
    orCode |= sv_.outcode[idx[k]];
    andCode &= sv_.outcode[idx[k]];
  }
  if ((orCode & kOutInvalid) || andCode != 0) return;
  const double area = orCode == 0 ? windowArea2(sv_, idx, count) : homogeneousArea(sv_, idx, count);
  const bool front = plan_.frontFaceCCW ? area > 0 : area < 0;
  if (plan_.cullEnabled &&
      (plan_.cullFace == Face::FrontAndBack || (plan_.cullFace == Face::Front) == front))
    return;
  const PolygonMode mode = front ? plan_.polygonModeFront : plan_.polygonModeBack;
  const bool back = sv_.twoSided && !front;
  if (mode != PolygonMode::Fill) {
    outline(idx, p, orCode, back, mode);
    return;
  }
  const uint32_t n = count;
  const uint32_t pivot = idx[p.pivot];
  const auto wrap = [n](uint32_t k) { return k < n ? k : k - n; };  // k < 2n
  for (uint32_t k = 1; k + 1 < n; ++k)
    fillTriangle(pivot, idx[wrap(p.pivot + k)], idx[wrap(p.pivot + k + 1)], p.provoking, back);
}

void PrimitiveOutput::fillTriangle(uint32_t a, uint32_t b, uint32_t c, uint32_t provoking,
                                   bool back) {
  const uint16_t oa = sv_.outcode[a], ob = sv_.outcode[b], oc = sv_.outcode[c];
  if ((oa & ob & oc) != 0) return;
  const uint16_t orCode = oa | ob | oc;
  if (orCode == 0) {
    const raster::Vertex &wa = sv_.win[a], &wb = sv_.win[b], &wc = sv_.win[c];
    // Nothing to change in the vertices: hand over the shaded ones.
    if (!back && !plan_.flatShade && !plan_.offsetFill && usableInvW(wa.invW) &&
        usableInvW(wb.invW) && usableInvW(wc.invW)) {
      sink_.triangle(wa, wb, wc, 0.0f);
      return;
    }
    raster::Vertex v[3];
    loadWindow(a, back, v[0]);
    loadWindow(b, back, v[1]);
    loadWindow(c, back, v[2]);
    const double w[3] = {sv_.clipW(a), sv_.clipW(b), sv_.clipW(c)};
    if (plan_.flatShade) applyFlat(v[0], provoking, back);
    const float offset = plan_.offsetFill ? offsetFor(v, 3) : 0.0f;
    fixInvW(v, w, 3);
    sink_.triangle(v[0], v[1], v[2], offset);
    return;
  }
  s_.poly.resize(3);
  loadClipVertex(a, true, s_.poly[0]);
  loadClipVertex(b, true, s_.poly[1]);
  loadClipVertex(c, true, s_.poly[2]);
  clipPolygon(s_.poly, s_.clipScratch, orCode);
  if (s_.poly.empty()) return;
  clipToWindow(back);
  const std::size_t n = s_.win.size();
  if (plan_.flatShade) applyFlat(s_.win[0], provoking, back);
  const float offset = plan_.offsetFill ? offsetFor(s_.win.data(), n) : 0.0f;
  fixInvW(s_.win.data(), s_.w.data(), n);
  for (std::size_t k = 1; k + 1 < n; ++k)
    sink_.triangle(s_.win[0], s_.win[k], s_.win[k + 1], offset);
}

void PrimitiveOutput::outline(const uint32_t* idx, const PolygonRef& p, uint16_t orCode, bool back,
                              PolygonMode mode) {
  if (orCode == 0) {
    s_.win.resize(p.count);
    s_.w.resize(p.count);
    s_.edge.resize(p.count);
    for (uint32_t k = 0; k < p.count; ++k) {
      loadWindow(idx[k], back, s_.win[k]);
      s_.w[k] = sv_.clipW(idx[k]);
      s_.edge[k] = !p.edgeFlags || edgeFlag(idx[k]);
    }
  } else {
    s_.poly.resize(p.count);
    for (uint32_t k = 0; k < p.count; ++k)
      loadClipVertex(idx[k], !p.edgeFlags || edgeFlag(idx[k]), s_.poly[k]);
    clipPolygon(s_.poly, s_.clipScratch, orCode);
    if (s_.poly.empty()) return;
    clipToWindow(back);
  }
  const std::size_t n = s_.win.size();
  fixInvW(s_.win.data(), s_.w.data(), n);
  if (mode == PolygonMode::Line) {
    const float offset = plan_.offsetLine ? offsetFor(s_.win.data(), n) : 0.0f;
    // The stipple counter restarts at the polygon's first rasterized edge
    // only (GL 1.5 §3.5.4); the edges continue its pattern.
    sink_.resetLineStipple();
    for (std::size_t k = 0; k < n; ++k) {
      if (!s_.edge[k]) continue;
      raster::Vertex a = s_.win[k];
      if (plan_.flatShade) applyFlat(a, p.provoking, back);
      sink_.line(a, s_.win[(k + 1) % n], offset);
    }
  } else {
    const float offset = plan_.offsetPoint ? offsetFor(s_.win.data(), n) : 0.0f;
    for (std::size_t k = 0; k < n; ++k) {
      if (!s_.edge[k]) continue;
      raster::Vertex v = s_.win[k];
      if (plan_.flatShade) applyFlat(v, p.provoking, back);
      sink_.point(v, offset);
    }
  }
}

void PrimitiveOutput::line(const LineRef& l) {
  if (l.resetStipple) sink_.resetLineStipple();
  const uint16_t oa = sv_.outcode[l.a], ob = sv_.outcode[l.b];
  if (((oa | ob) & kOutInvalid) || (oa & ob) != 0) return;
  raster::Vertex v[2];
  double w[2];
  if ((oa | ob) == 0) {
    loadWindow(l.a, false, v[0]);
    loadWindow(l.b, false, v[1]);
    w[0] = sv_.clipW(l.a);
    w[1] = sv_.clipW(l.b);
  } else {
    ClipVertex ca, cb;
    loadClipVertex(l.a, true, ca);
    loadClipVertex(l.b, true, cb);
    if (!clipLine(ca, cb, oa | ob)) return;
    v[0].v = ca.v;
    v[1].v = cb.v;
    toWindow(plan_, ca.clip, v[0]);
    toWindow(plan_, cb.clip, v[1]);
    w[0] = ca.clip.w;
    w[1] = cb.clip.w;
  }
  if (plan_.flatShade) applyFlat(v[0], l.provoking, false);
  fixInvW(v, w, 2);
  sink_.line(v[0], v[1], 0.0f);
}

void PrimitiveOutput::point(uint32_t i) {
  if (sv_.outcode[i] != 0) return;  // a point outside the view volume is culled
  raster::Vertex v = sv_.win[i];
  const double w = sv_.clipW(i);
  fixInvW(&v, &w, 1);
  sink_.point(v, 0.0f);
}

}  // namespace softgl::pipeline
