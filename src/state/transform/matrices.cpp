#include "state/transform/matrices.hpp"

#include <cmath>
#include <numbers>

#include <glm/gtc/type_ptr.hpp>

#include "state/core/gl_checks.hpp"

namespace softgl::state {

MatrixStack& currentMatrixStack(Context& ctx) {
  switch (ctx.transform.matrixMode) {
    case GL_PROJECTION:
      return ctx.transform.projection;
    case GL_TEXTURE:
      return ctx.transform.texture[static_cast<size_t>(ctx.transform.activeTexture)];
    default:
      return ctx.transform.modelview;
  }
}

namespace {

// Every matrix command ends here: replace the top and mark the plan stale.
void setTop(Context& ctx, const glm::dmat4& m) {
  currentMatrixStack(ctx).top() = m;
  ctx.dirty |= kDirtyTransform | kDirtyLighting;  // the normal matrix follows the modelview
}

glm::dmat4 fromArray(const Matrix16& m) {
  return glm::make_mat4(m.data());
}

}  // namespace

glm::dmat4 rotationMatrix(double angleDeg, double x, double y, double z) {
  const double len = std::sqrt(x * x + y * y + z * z);
  // A zero (or non-finite) axis has no direction: GL leaves the result
  // undefined; we choose the identity so no NaN reaches the stack.
  if (!(len > 0.0) || !std::isfinite(len)) return glm::dmat4(1.0);
  x /= len, y /= len, z /= len;
  const double a = angleDeg * std::numbers::pi / 180.0;
  const double c = std::cos(a), s = std::sin(a), t = 1.0 - c;
  glm::dmat4 r(1.0);  // r[col][row]
  r[0][0] = x * x * t + c, r[1][0] = x * y * t - z * s, r[2][0] = x * z * t + y * s;
  r[0][1] = y * x * t + z * s, r[1][1] = y * y * t + c, r[2][1] = y * z * t - x * s;
  r[0][2] = x * z * t - y * s, r[1][2] = y * z * t + x * s, r[2][2] = z * z * t + c;
  return r;
}

glm::dmat4 frustumMatrix(double l, double r, double b, double t, double n, double f) {
  glm::dmat4 m(0.0);
  m[0][0] = 2.0 * n / (r - l);
  m[1][1] = 2.0 * n / (t - b);
  m[2][0] = (r + l) / (r - l);
  m[2][1] = (t + b) / (t - b);
  m[2][2] = -(f + n) / (f - n);
  m[2][3] = -1.0;
  m[3][2] = -2.0 * f * n / (f - n);
  return m;
}

glm::dmat4 orthoMatrix(double l, double r, double b, double t, double n, double f) {
  glm::dmat4 m(1.0);
  m[0][0] = 2.0 / (r - l);
  m[1][1] = 2.0 / (t - b);
  m[2][2] = -2.0 / (f - n);
  m[3][0] = -(r + l) / (r - l);
  m[3][1] = -(t + b) / (t - b);
  m[3][2] = -(f + n) / (f - n);
  return m;
}

void matrixMode(Context& ctx, GLenum mode) {
  if (rejectInsideBeginEnd(ctx)) return;
  if (mode != GL_MODELVIEW && mode != GL_PROJECTION && mode != GL_TEXTURE) {
    ctx.setError(GL_INVALID_ENUM);
    return;
  }
  ctx.transform.matrixMode = mode;
}

void activeTexture(Context& ctx, GLenum unit) {
  if (rejectInsideBeginEnd(ctx)) return;
  if (unit < GL_TEXTURE0 || unit >= GL_TEXTURE0 + static_cast<GLenum>(kMaxTextureUnits)) {
    ctx.setError(GL_INVALID_ENUM);
    return;
  }
  ctx.transform.activeTexture = static_cast<int>(unit - GL_TEXTURE0);
}

void loadIdentity(Context& ctx) {
  if (rejectInsideBeginEnd(ctx)) return;
  setTop(ctx, glm::dmat4(1.0));
}

void loadMatrix(Context& ctx, const Matrix16& m) {
  if (rejectInsideBeginEnd(ctx)) return;
  setTop(ctx, fromArray(m));
}

void multMatrix(Context& ctx, const Matrix16& m) {
  if (rejectInsideBeginEnd(ctx)) return;
  setTop(ctx, currentMatrixStack(ctx).top() * fromArray(m));
}

void loadTransposeMatrix(Context& ctx, const Matrix16& m) {
  if (rejectInsideBeginEnd(ctx)) return;
  setTop(ctx, glm::transpose(fromArray(m)));
}

void multTransposeMatrix(Context& ctx, const Matrix16& m) {
  if (rejectInsideBeginEnd(ctx)) return;
  setTop(ctx, currentMatrixStack(ctx).top() * glm::transpose(fromArray(m)));
}

void pushMatrix(Context& ctx) {
  if (rejectInsideBeginEnd(ctx)) return;
  MatrixStack& s = currentMatrixStack(ctx);
  if (static_cast<int>(s.stack.size()) >= s.maxDepth) {
    ctx.setError(GL_STACK_OVERFLOW);
    return;
  }
  s.stack.push_back(s.top());
}

void popMatrix(Context& ctx) {
  if (rejectInsideBeginEnd(ctx)) return;
  MatrixStack& s = currentMatrixStack(ctx);
  if (s.stack.size() <= 1) {
    ctx.setError(GL_STACK_UNDERFLOW);
    return;
  }
  s.stack.pop_back();
  ctx.dirty |= kDirtyTransform | kDirtyLighting;
}

void translate(Context& ctx, double x, double y, double z) {
  if (rejectInsideBeginEnd(ctx)) return;
  glm::dmat4 t(1.0);
  t[3] = glm::dvec4(x, y, z, 1.0);
  setTop(ctx, currentMatrixStack(ctx).top() * t);
}

void rotate(Context& ctx, double angleDeg, double x, double y, double z) {
  if (rejectInsideBeginEnd(ctx)) return;
  setTop(ctx, currentMatrixStack(ctx).top() * rotationMatrix(angleDeg, x, y, z));
}

void scale(Context& ctx, double x, double y, double z) {
  if (rejectInsideBeginEnd(ctx)) return;
  const glm::dmat4 s(glm::dvec4(x, 0, 0, 0), glm::dvec4(0, y, 0, 0), glm::dvec4(0, 0, z, 0),
                     glm::dvec4(0, 0, 0, 1));
  setTop(ctx, currentMatrixStack(ctx).top() * s);
}

void frustum(Context& ctx, double l, double r, double b, double t, double n, double f) {
  if (rejectInsideBeginEnd(ctx)) return;
  if (n <= 0.0 || f <= 0.0 || l == r || b == t || n == f) {
    ctx.setError(GL_INVALID_VALUE);
    return;
  }
  setTop(ctx, currentMatrixStack(ctx).top() * frustumMatrix(l, r, b, t, n, f));
}

void ortho(Context& ctx, double l, double r, double b, double t, double n, double f) {
  if (rejectInsideBeginEnd(ctx)) return;
  if (l == r || b == t || n == f) {
    ctx.setError(GL_INVALID_VALUE);
    return;
  }
  setTop(ctx, currentMatrixStack(ctx).top() * orthoMatrix(l, r, b, t, n, f));
}

}  // namespace softgl::state
