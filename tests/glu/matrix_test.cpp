// The GLU matrices against their closed forms (GLU 1.3 §4.1, §4.2).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "glu/matrix.hpp"

namespace softgl::glu {
namespace {

void expectMatrixNear(const Mat4& actual, const Mat4& expected, double tolerance = 1e-12) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      EXPECT_NEAR(actual[c][r], expected[c][r], tolerance) << "column " << c << " row " << r;
}

TEST(GluMatrix, PerspectiveClosedForm) {
  // fovy 90 gives cot(45) = 1; column-major like glGetDoublev.
  const auto m = perspective(90.0, 2.0, 1.0, 11.0);
  ASSERT_TRUE(m.has_value());
  Mat4 expected(0.0);
  expected[0][0] = 0.5;
  expected[1][1] = 1.0;
  expected[2][2] = -12.0 / 10.0;
  expected[2][3] = -1.0;
  expected[3][2] = -2.0 * 11.0 / 10.0;
  expectMatrixNear(*m, expected);

  const double f = 1.0 / std::tan(30.0 / 2.0 * std::numbers::pi / 180.0);
  const auto narrow = perspective(30.0, 1.0, 0.5, 100.0);
  ASSERT_TRUE(narrow.has_value());
  EXPECT_NEAR((*narrow)[0][0], f, 1e-12);
  EXPECT_NEAR((*narrow)[1][1], f, 1e-12);
}

TEST(GluMatrix, PerspectiveRejectsDegenerateFrusta) {
  EXPECT_FALSE(perspective(0.0, 1.0, 1.0, 2.0).has_value());
  EXPECT_FALSE(perspective(60.0, 0.0, 1.0, 2.0).has_value());
  EXPECT_FALSE(perspective(60.0, 1.0, 2.0, 2.0).has_value());
}

TEST(GluMatrix, LookAtMapsEyeCentreAndUp) {
  const glm::dvec3 eye(1.0, 2.0, 3.0), center(4.0, -2.0, 3.0), up(0.0, 0.0, 1.0);
  const Mat4 m = lookAt(eye, center, up);
  const glm::dvec4 e = m * glm::dvec4(eye, 1.0);
  EXPECT_NEAR(glm::length(glm::dvec3(e)), 0.0, 1e-6);
  const glm::dvec4 c = m * glm::dvec4(center, 1.0);
  EXPECT_NEAR(c.x, 0.0, 1e-6);
  EXPECT_NEAR(c.y, 0.0, 1e-6);
  EXPECT_NEAR(c.z, -5.0, 1e-6);  // |center - eye| down -z
  const glm::dvec4 u = m * glm::dvec4(up, 0.0);
  EXPECT_NEAR(u.x, 0.0, 1e-6);
  EXPECT_NEAR(u.y, 1.0, 1e-6);
  // A rotation (in single precision, as GL keeps it): orthonormal upper 3x3.
  const glm::dmat3 r(m);
  const glm::dmat3 identity = glm::transpose(r) * r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(identity[i][j], i == j ? 1.0 : 0.0, 1e-6);
}

TEST(GluMatrix, LookAtDownMinusZIsATranslation) {
  Mat4 expected(1.0);
  expected[3] = glm::dvec4(-1.0, -2.0, -3.0, 1.0);
  expectMatrixNear(lookAt({1, 2, 3}, {1, 2, -7}, {0, 1, 0}), expected, 0.0);
}

TEST(GluMatrix, Ortho2DClosedForm) {
  Mat4 expected(1.0);
  expected[0][0] = 2.0 / 4.0;
  expected[1][1] = 2.0 / 2.0;
  expected[2][2] = -1.0;
  expected[3][0] = -(3.0 + -1.0) / 4.0;
  expected[3][1] = -(5.0 + 3.0) / 2.0;
  expectMatrixNear(ortho2D(-1.0, 3.0, 3.0, 5.0), expected);
}

TEST(GluMatrix, PickMatrixMapsThePickRegionOntoClipSpace) {
  const Viewport vp{10.0, 20.0, 200.0, 100.0};
  const auto m = pickMatrix(60.0, 50.0, 20.0, 10.0, vp);
  ASSERT_TRUE(m.has_value());
  // Window (50, 45) is the pick region's lower-left corner, (70, 55) its upper right.
  auto ndc = [&](double wx, double wy) {
    return glm::dvec4(2.0 * (wx - vp.x) / vp.width - 1.0, 2.0 * (wy - vp.y) / vp.height - 1.0, 0.25,
                      1.0);
  };
  const glm::dvec4 low = *m * ndc(50.0, 45.0), high = *m * ndc(70.0, 55.0);
  EXPECT_NEAR(low.x, -1.0, 1e-12);
  EXPECT_NEAR(low.y, -1.0, 1e-12);
  EXPECT_NEAR(high.x, 1.0, 1e-12);
  EXPECT_NEAR(high.y, 1.0, 1e-12);
  EXPECT_NEAR(low.z, 0.25, 1e-12);
  EXPECT_FALSE(pickMatrix(0.0, 0.0, 0.0, 5.0, vp).has_value());
  EXPECT_FALSE(pickMatrix(0.0, 0.0, 5.0, -1.0, vp).has_value());
}

TEST(GluMatrix, ProjectUnprojectRoundTrip) {
  const Mat4 proj = *perspective(50.0, 1.5, 0.5, 30.0);
  const Mat4 model = lookAt({2.0, 3.0, 9.0}, {0.0, 0.5, 0.0}, {0.0, 1.0, 0.0});
  const Viewport vp{5.0, 7.0, 640.0, 480.0};
  for (const glm::dvec3 p :
       {glm::dvec3(0.0), glm::dvec3(1.0, -2.0, 0.5), glm::dvec3(-3.0, 1.0, -4.0)}) {
    const auto win = project(p, model, proj, vp);
    ASSERT_TRUE(win.has_value());
    EXPECT_GT(win->z, 0.0);
    EXPECT_LT(win->z, 1.0);
    const auto back = unproject4(glm::dvec4(*win, 1.0), model, proj, vp, 0.0, 1.0);
    ASSERT_TRUE(back.has_value());
    const glm::dvec3 obj = glm::dvec3(*back) / back->w;
    EXPECT_NEAR(glm::distance(obj, p), 0.0, 1e-9);
  }
}

TEST(GluMatrix, ProjectMapsNdcOntoTheViewport) {
  const Mat4 identity(1.0);
  const Viewport vp{10.0, 20.0, 100.0, 50.0};
  const auto win = project({-1.0, 1.0, 0.0}, identity, identity, vp);
  ASSERT_TRUE(win.has_value());
  EXPECT_DOUBLE_EQ(win->x, 10.0);
  EXPECT_DOUBLE_EQ(win->y, 70.0);
  EXPECT_DOUBLE_EQ(win->z, 0.5);
  // w == 0 after projection has no window position.
  Mat4 flat(1.0);
  flat[3][3] = 0.0;
  EXPECT_FALSE(project({0.0, 0.0, 0.0}, identity, flat, vp).has_value());
}

TEST(GluMatrix, Unproject4HonoursClipWAndDepthRange) {
  const Mat4 identity(1.0);
  const Viewport vp{0.0, 0.0, 2.0, 2.0};
  // Depth range [0.2, 0.6]: window z 0.4 is ndc 0.
  const auto obj = unproject4({1.0, 1.0, 0.4, 3.0}, identity, identity, vp, 0.2, 0.6);
  ASSERT_TRUE(obj.has_value());
  EXPECT_NEAR(obj->z, 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(obj->w, 3.0);
  EXPECT_FALSE(unproject4({1.0, 1.0, 0.4, 1.0}, Mat4(0.0), identity, vp, 0.0, 1.0).has_value());
}

TEST(GluMatrix, InvertRejectsSingularMatrices) {
  Mat4 singular(1.0);
  singular[2] = singular[1];
  EXPECT_FALSE(invert(singular).has_value());
  const Mat4 m = *perspective(60, 1, 1, 10) * lookAt({1, 2, 3}, {0, 0, 0}, {0, 1, 0});
  const auto inverse = invert(m);
  ASSERT_TRUE(inverse.has_value());
  const Mat4 product = m * *inverse;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) EXPECT_NEAR(product[c][r], c == r ? 1.0 : 0.0, 1e-12);
}

}  // namespace
}  // namespace softgl::glu
