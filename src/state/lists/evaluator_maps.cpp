// glMap1/glMap2, glMapGrid and glGetMap (GL 1.5 §5.1, §6.1.3).
#include "state/lists/evaluators.hpp"
#include "state/core/gl_checks.hpp"

namespace softgl::state {

namespace {

constexpr int kComponents[kEvalTargets] = {4, 1, 3, 1, 2, 3, 4, 3, 4};
// Table 5.1's initial value of each map's single control point.
constexpr float kInitialPoint[kEvalTargets][4] = {{1, 1, 1, 1}, {1, 0, 0, 0}, {0, 0, 1, 0},
                                                  {0, 0, 0, 0}, {0, 0, 0, 0}, {0, 0, 0, 0},
                                                  {0, 0, 0, 1}, {0, 0, 0, 0}, {0, 0, 0, 1}};

// The map index of a glMap1 (dims 1) or glMap2 (dims 2) target, or -1.
int targetIndex(GLenum target, int dims) {
  const GLenum first = dims == 1 ? GL_MAP1_COLOR_4 : GL_MAP2_COLOR_4;
  if (target < first || target >= first + GLenum(kEvalTargets)) return -1;
  return int(target - first);
}

bool validOrder(GLint order) {
  return order >= 1 && order <= kMaxEvalOrder;
}

// Texture maps evaluate unit 0 only: defining one with another active unit
// is an error (GL 1.3 and later, §5.1).
bool texTargetOnOtherUnit(const Context& ctx, int index) {
  return index >= kEvalTexCoord1 && index <= kEvalTexCoord4 && ctx.transform.activeTexture != 0;
}

}  // namespace

EvaluatorState::EvaluatorState() {
  for (int t = 0; t < kEvalTargets; ++t) {
    const float* p = kInitialPoint[t];
    map1[std::size_t(t)].points.assign(p, p + kComponents[t]);
    map2[std::size_t(t)].points.assign(p, p + kComponents[t]);
  }
}

int evalComponents(GLenum target, int dims) {
  const int i = targetIndex(target, dims);
  return i < 0 ? 0 : kComponents[i];
}

template <typename T>
std::vector<float> copyMap1Points(GLenum target, GLint stride, GLint order, const T* points) {
  const int k = evalComponents(target, 1);
  std::vector<float> out;
  if (k == 0 || !validOrder(order) || stride < k || !points) return out;
  out.reserve(std::size_t(order * k));
  for (GLint i = 0; i < order; ++i)
    for (int c = 0; c < k; ++c)
      out.push_back(float(points[std::size_t(i) * std::size_t(stride) + std::size_t(c)]));
  return out;
}

template <typename T>
std::vector<float> copyMap2Points(GLenum target, GLint ustride, GLint uorder, GLint vstride,
                                  GLint vorder, const T* points) {
  const int k = evalComponents(target, 2);
  std::vector<float> out;
  if (k == 0 || !validOrder(uorder) || !validOrder(vorder) || ustride < k || vstride < k || !points)
    return out;
  out.reserve(std::size_t(uorder * vorder * k));
  for (GLint i = 0; i < uorder; ++i)
    for (GLint j = 0; j < vorder; ++j)
      for (int c = 0; c < k; ++c)
        out.push_back(float(points[std::size_t(i) * std::size_t(ustride) +
                                   std::size_t(j) * std::size_t(vstride) + std::size_t(c)]));
  return out;
}

template std::vector<float> copyMap1Points(GLenum, GLint, GLint, const float*);
template std::vector<float> copyMap1Points(GLenum, GLint, GLint, const double*);
template std::vector<float> copyMap2Points(GLenum, GLint, GLint, GLint, GLint, const float*);
template std::vector<float> copyMap2Points(GLenum, GLint, GLint, GLint, GLint, const double*);

// The checks in Mesa's order, so that a call with several faults reports the
// same error.
void map1(Context& ctx, GLenum target, float u1, float u2, GLint stride, GLint order,
          const std::vector<float>& points) {
  if (rejectInsideBeginEnd(ctx)) return;
  if (u1 == u2 || !validOrder(order)) return ctx.setError(GL_INVALID_VALUE);
  const int index = targetIndex(target, 1);
  if (index < 0) return ctx.setError(GL_INVALID_ENUM);
  if (stride < kComponents[index] || points.empty()) return ctx.setError(GL_INVALID_VALUE);
  if (texTargetOnOtherUnit(ctx, index)) return ctx.setError(GL_INVALID_OPERATION);
  ctx.evaluators.map1[std::size_t(index)] = Map1{order, u1, u2, points};
}

void map2(Context& ctx, GLenum target, float u1, float u2, GLint ustride, GLint uorder, float v1,
          float v2, GLint vstride, GLint vorder, const std::vector<float>& points) {
  if (rejectInsideBeginEnd(ctx)) return;
  if (u1 == u2 || v1 == v2 || !validOrder(uorder) || !validOrder(vorder))
    return ctx.setError(GL_INVALID_VALUE);
  const int index = targetIndex(target, 2);
  if (index < 0) return ctx.setError(GL_INVALID_ENUM);
  const int k = kComponents[index];
  if (ustride < k || vstride < k || points.empty()) return ctx.setError(GL_INVALID_VALUE);
  if (texTargetOnOtherUnit(ctx, index)) return ctx.setError(GL_INVALID_OPERATION);
  ctx.evaluators.map2[std::size_t(index)] = Map2{uorder, vorder, u1, u2, v1, v2, points};
}

void mapGrid1(Context& ctx, GLint n, float u1, float u2) {
  if (rejectInsideBeginEnd(ctx)) return;
  if (n < 1) return ctx.setError(GL_INVALID_VALUE);
  EvalAttribs& e = ctx.evaluators.attribs;
  e.grid1n = n;
  e.grid1u1 = u1;
  e.grid1u2 = u2;
}

void mapGrid2(Context& ctx, GLint un, float u1, float u2, GLint vn, float v1, float v2) {
  if (rejectInsideBeginEnd(ctx)) return;
  if (un < 1 || vn < 1) return ctx.setError(GL_INVALID_VALUE);
  EvalAttribs& e = ctx.evaluators.attribs;
  e.grid2un = un;
  e.grid2vn = vn;
  e.grid2u1 = u1;
  e.grid2u2 = u2;
  e.grid2v1 = v1;
  e.grid2v2 = v2;
}

std::vector<double> getMap(Context& ctx, GLenum target, GLenum query) {
  if (rejectInsideBeginEnd(ctx)) return {};
  int index = targetIndex(target, 1);
  const int dims = index >= 0 ? 1 : 2;
  if (index < 0) index = targetIndex(target, 2);
  if (index < 0) {
    ctx.setError(GL_INVALID_ENUM);
    return {};
  }
  const EvaluatorState& ev = ctx.evaluators;
  if (dims == 1) {
    const Map1& m = ev.map1[std::size_t(index)];
    switch (query) {
      case GL_COEFF:
        return {m.points.begin(), m.points.end()};
      case GL_ORDER:
        return {double(m.order)};
      case GL_DOMAIN:
        return {m.u1, m.u2};
    }
  } else {
    const Map2& m = ev.map2[std::size_t(index)];
    switch (query) {
      case GL_COEFF:
        return {m.points.begin(), m.points.end()};
      case GL_ORDER:
        return {double(m.uorder), double(m.vorder)};
      case GL_DOMAIN:
        return {m.u1, m.u2, m.v1, m.v2};
    }
  }
  ctx.setError(GL_INVALID_ENUM);
  return {};
}

}  // namespace softgl::state
