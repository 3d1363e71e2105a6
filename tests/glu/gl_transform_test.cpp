// gluPerspective, gluLookAt, gluOrtho2D and gluPickMatrix multiply the
// current GL matrix (GLU 1.3 §4); read back with glGetDoublev.
#include "gl_context.hpp"
#include "glu/matrix.hpp"

#include <glm/gtc/type_ptr.hpp>

namespace softgl::glu::test {
namespace {

void expectMatrix(const std::vector<double>& actual, const Mat4& expected, double tolerance) {
  const double* e = glm::value_ptr(expected);
  for (int i = 0; i < 16; ++i) EXPECT_NEAR(actual[i], e[i], tolerance) << "element " << i;
}

using GluTransform = GluWithContext;

TEST_F(GluTransform, PerspectiveLoadsTheClosedFormOnIdentity) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(90.0, 2.0, 1.0, 11.0);
  const double expected[16] = {0.5, 0, 0, 0, 0, 1, 0, 0, 0, 0, -1.2, -1, 0, 0, -2.2, 0};
  // GL keeps matrices in single precision.
  expectMatrix(matrix(GL_PROJECTION_MATRIX), glm::make_mat4(expected), 1e-6);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST_F(GluTransform, PerspectiveMultipliesTheCurrentMatrix) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glScaled(2.0, 3.0, 4.0);
  gluPerspective(60.0, 1.25, 0.5, 50.0);
  const Mat4 expected =
      glm::scale(Mat4(1.0), glm::dvec3(2, 3, 4)) * *perspective(60.0, 1.25, 0.5, 50.0);
  expectMatrix(matrix(GL_PROJECTION_MATRIX), expected, 1e-5);
}

TEST_F(GluTransform, DegeneratePerspectiveLeavesTheMatrix) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(60.0, 1.0, 3.0, 3.0);
  expectMatrix(matrix(GL_PROJECTION_MATRIX), Mat4(1.0), 0.0);
}

TEST_F(GluTransform, LookAtMovesTheEyeToTheOrigin) {
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  gluLookAt(1.0, 2.0, 3.0, 1.0, 2.0, -7.0, 0.0, 1.0, 0.0);
  Mat4 expected(1.0);
  expected[3] = glm::dvec4(-1.0, -2.0, -3.0, 1.0);
  expectMatrix(matrix(GL_MODELVIEW_MATRIX), expected, 1e-6);

  glLoadIdentity();
  gluLookAt(0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0);  // looking down +x: +x goes to -z
  const double yaw[16] = {0, 0, -1, 0, 0, 1, 0, 0, 1, 0, 0, 0, 0, 0, 0, 1};
  expectMatrix(matrix(GL_MODELVIEW_MATRIX), glm::make_mat4(yaw), 1e-6);
}

TEST_F(GluTransform, Ortho2DIsGlOrthoWithUnitDepth) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluOrtho2D(-1.0, 3.0, 3.0, 5.0);
  expectMatrix(matrix(GL_PROJECTION_MATRIX), ortho2D(-1.0, 3.0, 3.0, 5.0), 1e-6);
  const double expected[16] = {0.5, 0, 0, 0, 0, 1, 0, 0, 0, 0, -1, 0, -0.5, -4, 0, 1};
  expectMatrix(matrix(GL_PROJECTION_MATRIX), glm::make_mat4(expected), 1e-6);
}

TEST_F(GluTransform, PickMatrixScalesAndCentresThePickRegion) {
  GLint viewport[4] = {0, 0, 32, 32};
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPickMatrix(8.0, 24.0, 4.0, 2.0, viewport);
  // scale 32/4, 32/2; centre (8, 24) moves to the origin: (32 - 16) / 4, (32 - 48) / 2.
  const double expected[16] = {8, 0, 0, 0, 0, 16, 0, 0, 0, 0, 1, 0, 4, -8, 0, 1};
  expectMatrix(matrix(GL_PROJECTION_MATRIX), glm::make_mat4(expected), 1e-6);
  gluPickMatrix(8.0, 24.0, 0.0, 2.0, viewport);  // an empty region changes nothing
  expectMatrix(matrix(GL_PROJECTION_MATRIX), glm::make_mat4(expected), 1e-6);
}

TEST_F(GluTransform, ProjectAndUnProjectWithTheContextsMatrices) {
  glViewport(0, 0, kSize, kSize);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(45.0, 1.0, 1.0, 10.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  gluLookAt(0.0, 0.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
  double model[16], proj[16];
  GLint view[4];
  glGetDoublev(GL_MODELVIEW_MATRIX, model);
  glGetDoublev(GL_PROJECTION_MATRIX, proj);
  glGetIntegerv(GL_VIEWPORT, view);
  double wx, wy, wz;
  ASSERT_EQ(gluProject(0.0, 0.0, 0.0, model, proj, view, &wx, &wy, &wz), GL_TRUE);
  EXPECT_NEAR(wx, 16.0, 1e-5);  // the look-at centre lands mid-viewport
  EXPECT_NEAR(wy, 16.0, 1e-5);
  double ox, oy, oz;
  ASSERT_EQ(gluUnProject(wx + 3.0, wy - 2.0, wz, model, proj, view, &ox, &oy, &oz), GL_TRUE);
  double bx, by, bz;
  ASSERT_EQ(gluProject(ox, oy, oz, model, proj, view, &bx, &by, &bz), GL_TRUE);
  EXPECT_NEAR(bx, wx + 3.0, 1e-6);
  EXPECT_NEAR(by, wy - 2.0, 1e-6);
  EXPECT_NEAR(bz, wz, 1e-9);
  double w4;
  ASSERT_EQ(gluUnProject4(wx, wy, wz, 1.0, model, proj, view, 0.0, 1.0, &ox, &oy, &oz, &w4),
            GL_TRUE);
  EXPECT_NEAR(ox / w4, 0.0, 1e-6);
  const double singular[16] = {};
  EXPECT_EQ(gluUnProject(1, 1, 1, singular, proj, view, &ox, &oy, &oz), GL_FALSE);
}

}  // namespace
}  // namespace softgl::glu::test
