// Matrix stacks and the transformation commands against closed forms.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "state/transform/matrices.hpp"
#include "state/vertex/immediate_input.hpp"
#include "state/transform/viewport.hpp"

namespace softgl::state {
namespace {

void expectNear(const glm::dmat4& a, const glm::dmat4& b, double eps = 1e-12) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) EXPECT_NEAR(a[c][r], b[c][r], eps) << "col " << c << " row " << r;
}

TEST(StateMatrices, RotateAboutZMatchesClosedForm) {
  Context ctx({});
  rotate(ctx, 30.0, 0, 0, 5);  // axis is normalized
  const double c = std::cos(std::numbers::pi / 6), s = std::sin(std::numbers::pi / 6);
  glm::dmat4 want(1.0);
  want[0][0] = c, want[0][1] = s, want[1][0] = -s, want[1][1] = c;
  expectNear(ctx.transform.modelview.top(), want);
}

TEST(StateMatrices, RotateArbitraryAxisMapsAxisToItselfAndIsOrthonormal) {
  const glm::dmat4 r = rotationMatrix(73.0, 1, 2, 3);
  const glm::dvec3 axis = glm::normalize(glm::dvec3(1, 2, 3));
  const glm::dvec4 moved = r * glm::dvec4(axis, 0);
  EXPECT_NEAR(moved.x, axis.x, 1e-12);
  EXPECT_NEAR(moved.y, axis.y, 1e-12);
  EXPECT_NEAR(moved.z, axis.z, 1e-12);
  expectNear(glm::transpose(r) * r, glm::dmat4(1.0));
  // The angle: a vector orthogonal to the axis turns by 73 degrees.
  const glm::dvec3 u = glm::normalize(glm::cross(axis, glm::dvec3(0, 0, 1)));
  const glm::dvec3 v = glm::dvec3(r * glm::dvec4(u, 0));
  EXPECT_NEAR(std::acos(glm::dot(u, v)) * 180.0 / std::numbers::pi, 73.0, 1e-9);
  // Right-handed: turning u about the axis goes towards axis x u.
  EXPECT_GT(glm::dot(glm::cross(u, v), axis), 0.0);
}

TEST(StateMatrices, RotateWithZeroAxisLeavesAFiniteMatrix) {
  Context ctx({});
  translate(ctx, 1, 2, 3);
  const glm::dmat4 before = ctx.transform.modelview.top();
  rotate(ctx, 45.0, 0, 0, 0);
  expectNear(ctx.transform.modelview.top(), before);
  EXPECT_EQ(ctx.error, GL_NO_ERROR);
}

TEST(StateMatrices, FrustumAndOrthoMatchTheSpec) {
  Context ctx({});
  matrixMode(ctx, GL_PROJECTION);
  frustum(ctx, -1, 3, -2, 4, 1, 10);
  const glm::dmat4& p = ctx.transform.projection.top();
  EXPECT_DOUBLE_EQ(p[0][0], 2.0 / 4.0);
  EXPECT_DOUBLE_EQ(p[1][1], 2.0 / 6.0);
  EXPECT_DOUBLE_EQ(p[2][0], 2.0 / 4.0);
  EXPECT_DOUBLE_EQ(p[2][1], 2.0 / 6.0);
  EXPECT_DOUBLE_EQ(p[2][2], -11.0 / 9.0);
  EXPECT_DOUBLE_EQ(p[2][3], -1.0);
  EXPECT_DOUBLE_EQ(p[3][2], -20.0 / 9.0);
  EXPECT_DOUBLE_EQ(p[3][3], 0.0);
  // The near plane's corners map to the clip volume's corners.
  const glm::dvec4 c = p * glm::dvec4(-1, -2, -1, 1);
  EXPECT_DOUBLE_EQ(c.x / c.w, -1.0);
  EXPECT_DOUBLE_EQ(c.y / c.w, -1.0);
  EXPECT_DOUBLE_EQ(c.z / c.w, -1.0);

  const glm::dmat4 o = orthoMatrix(0, 4, 0, 2, -1, 3);
  const glm::dvec4 a = o * glm::dvec4(4, 2, -3, 1);  // right, top, far (z = -far)
  EXPECT_DOUBLE_EQ(a.x, 1.0);
  EXPECT_DOUBLE_EQ(a.y, 1.0);
  EXPECT_DOUBLE_EQ(a.z, 1.0);
  EXPECT_EQ(ctx.error, GL_NO_ERROR);
}

TEST(StateMatrices, FrustumAndOrthoErrorsLeaveTheMatrix) {
  const double bad[][6] = {{-1, 1, -1, 1, 0, 10}, {-1, 1, -1, 1, 1, -2}, {1, 1, -1, 1, 1, 2},
                           {-1, 1, 2, 2, 1, 2},   {-1, 1, -1, 1, 2, 2},  {-1, 1, -1, 1, -1, 2}};
  for (const auto& a : bad) {
    Context ctx({});
    frustum(ctx, a[0], a[1], a[2], a[3], a[4], a[5]);
    EXPECT_EQ(ctx.error, GL_INVALID_VALUE);
    expectNear(ctx.transform.modelview.top(), glm::dmat4(1.0));
  }
  Context ctx({});
  ortho(ctx, 1, 1, 0, 1, 0, 1);
  EXPECT_EQ(ctx.error, GL_INVALID_VALUE);
  ctx.error = GL_NO_ERROR;
  ortho(ctx, 0, 1, 0, 1, 0.5, 0.5);
  EXPECT_EQ(ctx.error, GL_INVALID_VALUE);
  ctx.error = GL_NO_ERROR;
  ortho(ctx, 0, 1, 0, 1, 1, -1);  // near > far is legal for glOrtho
  EXPECT_EQ(ctx.error, GL_NO_ERROR);
}

TEST(StateMatrices, PushPopLimitsAndErrors) {
  Context ctx({});
  const struct {
    GLenum mode;
    int depth;
  } stacks[] = {{GL_MODELVIEW, kMaxModelviewStackDepth},
                {GL_PROJECTION, kMaxProjectionStackDepth},
                {GL_TEXTURE, kMaxTextureStackDepth}};
  for (const auto& s : stacks) {
    matrixMode(ctx, s.mode);
    popMatrix(ctx);
    EXPECT_EQ(ctx.error, GL_STACK_UNDERFLOW);
    ctx.error = GL_NO_ERROR;
    for (int i = 1; i < s.depth; ++i) {
      translate(ctx, i, 0, 0);
      pushMatrix(ctx);
    }
    EXPECT_EQ(ctx.error, GL_NO_ERROR);
    EXPECT_EQ(static_cast<int>(currentMatrixStack(ctx).stack.size()), s.depth);
    const glm::dmat4 top = currentMatrixStack(ctx).top();
    pushMatrix(ctx);
    EXPECT_EQ(ctx.error, GL_STACK_OVERFLOW);
    ctx.error = GL_NO_ERROR;
    EXPECT_EQ(static_cast<int>(currentMatrixStack(ctx).stack.size()), s.depth);
    expectNear(currentMatrixStack(ctx).top(), top);
    for (int i = 1; i < s.depth; ++i) popMatrix(ctx);
    EXPECT_EQ(ctx.error, GL_NO_ERROR);
    EXPECT_DOUBLE_EQ(currentMatrixStack(ctx).top()[3][0], 1.0);  // the first translate
  }
}

TEST(StateMatrices, PushCopiesAndPopRestores) {
  Context ctx({});
  scale(ctx, 2, 3, 4);
  pushMatrix(ctx);
  translate(ctx, 1, 1, 1);
  EXPECT_DOUBLE_EQ(ctx.transform.modelview.top()[3][1], 3.0);
  popMatrix(ctx);
  expectNear(ctx.transform.modelview.top(),
             glm::dmat4(glm::dvec4(2, 0, 0, 0), glm::dvec4(0, 3, 0, 0), glm::dvec4(0, 0, 4, 0),
                        glm::dvec4(0, 0, 0, 1)));
}

TEST(StateMatrices, LoadMultAndTransposeForms) {
  Context ctx({});
  Matrix16 m{};
  for (int i = 0; i < 16; ++i) m[static_cast<size_t>(i)] = i + 1;
  loadMatrix(ctx, m);
  EXPECT_DOUBLE_EQ(ctx.transform.modelview.top()[3][0], 13.0);  // column-major
  loadTransposeMatrix(ctx, m);
  EXPECT_DOUBLE_EQ(ctx.transform.modelview.top()[0][3], 13.0);
  loadIdentity(ctx);
  multTransposeMatrix(ctx, m);
  EXPECT_DOUBLE_EQ(ctx.transform.modelview.top()[1][0], 2.0);
  multMatrix(ctx, Matrix16{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 1});
  // M * T(1,0,0): the new column 3 is M's column 0 + column 3.
  EXPECT_DOUBLE_EQ(ctx.transform.modelview.top()[3][0], 1.0 + 4.0);
}

TEST(StateMatrices, ModeAndTextureUnitSelectTheStack) {
  Context ctx({});
  matrixMode(ctx, GL_COLOR);  // imaging subset only
  EXPECT_EQ(ctx.error, GL_INVALID_ENUM);
  EXPECT_EQ(ctx.transform.matrixMode, static_cast<GLenum>(GL_MODELVIEW));
  ctx.error = GL_NO_ERROR;
  matrixMode(ctx, GL_TEXTURE);
  activeTexture(ctx, GL_TEXTURE2);
  translate(ctx, 5, 0, 0);
  EXPECT_DOUBLE_EQ(ctx.transform.texture[2].top()[3][0], 5.0);
  EXPECT_DOUBLE_EQ(ctx.transform.texture[0].top()[3][0], 0.0);
  activeTexture(ctx, GL_TEXTURE0 + kMaxTextureUnits);
  EXPECT_EQ(ctx.error, GL_INVALID_ENUM);
  EXPECT_EQ(ctx.transform.activeTexture, 2);
}

TEST(StateMatrices, InsideBeginEndIsAnInvalidOperation) {
  Context ctx({});
  begin(ctx, GL_TRIANGLES);
  translate(ctx, 1, 0, 0);
  EXPECT_EQ(ctx.error, GL_INVALID_OPERATION);
  ctx.error = GL_NO_ERROR;
  pushMatrix(ctx);
  EXPECT_EQ(ctx.error, GL_INVALID_OPERATION);
  EXPECT_EQ(ctx.transform.modelview.stack.size(), 1u);
  end(ctx);
  expectNear(ctx.transform.modelview.top(), glm::dmat4(1.0));
}

TEST(StateMatrices, ViewportClampsAndRejectsNegativeSizes) {
  Context ctx({});
  viewport(ctx, -5, 7, 100000, 20);
  EXPECT_EQ(ctx.viewport.x, -5);
  EXPECT_EQ(ctx.viewport.width, kMaxViewportDim);
  EXPECT_EQ(ctx.viewport.height, 20);
  viewport(ctx, 0, 0, -1, 10);
  EXPECT_EQ(ctx.error, GL_INVALID_VALUE);
  EXPECT_EQ(ctx.viewport.width, kMaxViewportDim);
  depthRange(ctx, -1.0, 2.0);
  EXPECT_EQ(ctx.viewport.depthNear, 0.0);
  EXPECT_EQ(ctx.viewport.depthFar, 1.0);
}

}  // namespace
}  // namespace softgl::state
