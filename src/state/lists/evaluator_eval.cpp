// glEvalCoord, glEvalPoint and glEvalMesh (GL 1.5 §5.1). Evaluation runs in
// double with de Casteljau's algorithm (stable for every order up to 30) and
// issues the ordinary vertex commands; the current values are restored
// afterwards, as evaluated values do not update them.
#include <array>
#include <cmath>
#include <cstdint>

#include "state/lists/evaluators.hpp"
#include "state/core/gl_checks.hpp"
#include "state/vertex/immediate_input.hpp"

namespace softgl::state {

namespace {

using Point = std::array<double, 4>;

// The Bernstein polynomial of `n` control points of `k` components (stride
// `stride` floats) at t in [0,1] (extrapolated outside), and its derivative.
template <typename T>
void bezier(const T* p, int n, int k, std::size_t stride, double t, Point& value, Point* deriv) {
  std::array<Point, kMaxEvalOrder> w;
  for (int i = 0; i < n; ++i)
    for (int c = 0; c < k; ++c)
      w[std::size_t(i)][std::size_t(c)] = p[std::size_t(i) * stride + std::size_t(c)];
  for (int r = n - 1; r > 0; --r) {
    if (r == 1 && deriv) {  // the last two points span the tangent
      for (int c = 0; c < k; ++c)
        (*deriv)[std::size_t(c)] = double(n - 1) * (w[1][std::size_t(c)] - w[0][std::size_t(c)]);
    }
    for (int i = 0; i < r; ++i)
      for (int c = 0; c < k; ++c)
        w[std::size_t(i)][std::size_t(c)] = (1.0 - t) * w[std::size_t(i)][std::size_t(c)] +
                                            t * w[std::size_t(i + 1)][std::size_t(c)];
  }
  if (n == 1 && deriv) deriv->fill(0.0);
  value = w[0];
}

// A map's value at (u) or (u, v); the derivatives are with respect to u and
// v themselves (the domain scale applied).
struct Evaluated {
  Point p{}, du{}, dv{};
};

Evaluated eval1(const Map1& m, int k, double u) {
  Evaluated e;
  const double t = (u - double(m.u1)) / (double(m.u2) - double(m.u1));
  bezier(m.points.data(), m.order, k, std::size_t(k), t, e.p, nullptr);
  return e;
}

Evaluated eval2(const Map2& m, int k, double u, double v, bool derivs) {
  Evaluated e;
  const double s = (u - double(m.u1)) / (double(m.u2) - double(m.u1));
  const double t = (v - double(m.v1)) / (double(m.v2) - double(m.v1));
  // Each u row's curve in v, then the curve in u through the results.
  std::array<double, kMaxEvalOrder * 4> rows{}, rowsDv{};
  for (int i = 0; i < m.uorder; ++i) {
    Point q, dq;
    bezier(m.points.data() + std::size_t(i * m.vorder * k), m.vorder, k, std::size_t(k), t, q,
           derivs ? &dq : nullptr);
    for (int c = 0; c < k; ++c) {
      rows[std::size_t(i * k + c)] = q[std::size_t(c)];
      if (derivs) rowsDv[std::size_t(i * k + c)] = dq[std::size_t(c)];
    }
  }
  bezier(rows.data(), m.uorder, k, std::size_t(k), s, e.p, derivs ? &e.du : nullptr);
  if (derivs) {
    Point unused;
    bezier(rowsDv.data(), m.uorder, k, std::size_t(k), s, e.dv, &unused);
    for (int c = 0; c < k; ++c) {
      e.du[std::size_t(c)] /= double(m.u2) - double(m.u1);
      e.dv[std::size_t(c)] /= double(m.v2) - double(m.v1);
    }
  }
  return e;
}

constexpr int kComponentsOf[kEvalTargets] = {4, 1, 3, 1, 2, 3, 4, 3, 4};

// The highest-dimension enabled texture map, or -1.
int texMap(const std::array<bool, kEvalTargets>& on) {
  for (int t = kEvalTexCoord4; t >= kEvalTexCoord1; --t)
    if (on[std::size_t(t)]) return t;
  return -1;
}

int vertexMap(const std::array<bool, kEvalTargets>& on) {
  return on[kEvalVertex4] ? kEvalVertex4 : on[kEvalVertex3] ? kEvalVertex3 : -1;
}

// Issues the attribute commands of the evaluated non-vertex maps, then the vertex.
template <typename EvalFn>
void emit(Context& ctx, const std::array<bool, kEvalTargets>& on, EvalFn evalAt,
          const Point* autoNormal) {
  const int vmap = vertexMap(on);
  if (vmap < 0) return;  // no vertex map: nothing is generated
  const CurrentState saved = ctx.current;
  if (on[kEvalIndex]) index(ctx, float(evalAt(kEvalIndex).p[0]));
  if (on[kEvalColor4]) {
    const Point c = evalAt(kEvalColor4).p;
    color(ctx, float(c[0]), float(c[1]), float(c[2]), float(c[3]));
  }
  if (autoNormal) {
    normal(ctx, float((*autoNormal)[0]), float((*autoNormal)[1]), float((*autoNormal)[2]));
  } else if (on[kEvalNormal]) {
    const Point n = evalAt(kEvalNormal).p;
    normal(ctx, float(n[0]), float(n[1]), float(n[2]));
  }
  if (const int tmap = texMap(on); tmap >= 0) {
    Point t = evalAt(tmap).p;
    const int k = kComponentsOf[tmap];
    for (int c = k; c < 4; ++c) t[std::size_t(c)] = c == 3 ? 1.0 : 0.0;
    texCoord(ctx, 0, float(t[0]), float(t[1]), float(t[2]), float(t[3]));
  }
  const Point p = evalAt(vmap).p;
  vertex(ctx, float(p[0]), float(p[1]), float(p[2]), vmap == kEvalVertex4 ? float(p[3]) : 1.0f);
  ctx.current = saved;
}

// du x dv, normalized; for homogeneous maps the derivative of (x,y,z)/w up
// to the positive factor 1/w^2, which normalization removes.
Point analyticNormal(const Evaluated& e, bool homogeneous) {
  glm::dvec3 du(e.du[0], e.du[1], e.du[2]), dv(e.dv[0], e.dv[1], e.dv[2]);
  if (homogeneous) {
    const glm::dvec3 p(e.p[0], e.p[1], e.p[2]);
    du = du * e.p[3] - p * e.du[3];
    dv = dv * e.p[3] - p * e.dv[3];
  }
  glm::dvec3 n = glm::cross(du, dv);
  const double len = glm::length(n);
  if (len > 0 && std::isfinite(len)) n /= len;
  return {n.x, n.y, n.z, 0.0};
}

double gridCoord(double a, double b, int n, GLint i) {
  return i == n ? b : a + double(i) * (b - a) / double(n);
}

}  // namespace

void evalCoord1(Context& ctx, double u) {
  const EvaluatorState& ev = ctx.evaluators;
  const auto at = [&](int t) { return eval1(ev.map1[std::size_t(t)], kComponentsOf[t], u); };
  emit(ctx, ev.attribs.map1Enabled, at, nullptr);
}

void evalCoord2(Context& ctx, double u, double v) {
  const EvaluatorState& ev = ctx.evaluators;
  const auto& on = ev.attribs.map2Enabled;
  const auto at = [&](int t) {
    return eval2(ev.map2[std::size_t(t)], kComponentsOf[t], u, v, false);
  };
  const int vmap = vertexMap(on);
  if (vmap >= 0 && ev.attribs.autoNormal) {
    const Evaluated p = eval2(ev.map2[std::size_t(vmap)], kComponentsOf[vmap], u, v, true);
    const Point n = analyticNormal(p, vmap == kEvalVertex4);
    emit(ctx, on, at, &n);
    return;
  }
  emit(ctx, on, at, nullptr);
}

void evalPoint1(Context& ctx, GLint i) {
  const EvalAttribs& e = ctx.evaluators.attribs;
  evalCoord1(ctx, gridCoord(e.grid1u1, e.grid1u2, e.grid1n, i));
}

void evalPoint2(Context& ctx, GLint i, GLint j) {
  const EvalAttribs& e = ctx.evaluators.attribs;
  evalCoord2(ctx, gridCoord(e.grid2u1, e.grid2u2, e.grid2un, i),
             gridCoord(e.grid2v1, e.grid2v2, e.grid2vn, j));
}

namespace {

// Points first..last of one Begin/End of `prim`, `at(i)` issuing point i
// (a pair of them for GL_QUAD_STRIP).
// However large the grid, memory stays bounded: glBegin/glEnd draws its
// batch in pieces (state/vertex/immediate_input.cpp).
template <typename At>
void beginEnd(Context& ctx, GLenum prim, int64_t first, int64_t last, At at) {
  begin(ctx, prim);
  for (int64_t i = first; i <= last; ++i) at(i);
  end(ctx);
}

}  // namespace

// The equivalent Begin/End sequences of GL 1.5 §5.1.
// Loop counters are 64-bit: a range ending at INT_MAX terminates.
void evalMesh1(Context& ctx, GLenum mode, GLint i1, GLint i2) {
  if (rejectInsideBeginEnd(ctx)) return;
  if (mode != GL_POINT && mode != GL_LINE) return ctx.setError(GL_INVALID_ENUM);
  beginEnd(ctx, mode == GL_POINT ? GL_POINTS : GL_LINE_STRIP, i1, i2,
           [&](int64_t i) { evalPoint1(ctx, GLint(i)); });
}

void evalMesh2(Context& ctx, GLenum mode, GLint i1, GLint i2, GLint j1, GLint j2) {
  if (rejectInsideBeginEnd(ctx)) return;
  switch (mode) {
    case GL_FILL:
      for (int64_t j = j1; j < j2; ++j)
        beginEnd(ctx, GL_QUAD_STRIP, i1, i2, [&](int64_t i) {
          evalPoint2(ctx, GLint(i), GLint(j));
          evalPoint2(ctx, GLint(i), GLint(j + 1));
        });
      break;
    case GL_LINE:
      for (int64_t j = j1; j <= j2; ++j)
        beginEnd(ctx, GL_LINE_STRIP, i1, i2,
                 [&](int64_t i) { evalPoint2(ctx, GLint(i), GLint(j)); });
      for (int64_t i = i1; i <= i2; ++i)
        beginEnd(ctx, GL_LINE_STRIP, j1, j2,
                 [&](int64_t j) { evalPoint2(ctx, GLint(i), GLint(j)); });
      break;
    case GL_POINT:
      // One Begin/End per row: the same points.
      for (int64_t j = j1; j <= j2; ++j)
        beginEnd(ctx, GL_POINTS, i1, i2, [&](int64_t i) { evalPoint2(ctx, GLint(i), GLint(j)); });
      break;
    default:
      ctx.setError(GL_INVALID_ENUM);
  }
}

}  // namespace softgl::state
