// glClipPlane: planes are stored in eye coordinates, p_eye = p_obj * M^-1.
#include <cmath>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "state/transform/clip_planes.hpp"
#include "state/transform/matrices.hpp"
#include "state/vertex/immediate_input.hpp"

namespace softgl::state {
namespace {

TEST(StateClipPlane, TransformedByTheInverseModelviewAtCallTime) {
  Context ctx({});
  translate(ctx, 0, 0, -5);
  scale(ctx, 2, 2, 2);
  clipPlane(ctx, GL_CLIP_PLANE3, {0, 0, 1, 1});  // object z >= -1
  loadIdentity(ctx);
  const glm::dvec4 p = ctx.transform.clipPlaneEye[3];
  // An object point on the plane lies on the eye plane, one inside stays inside.
  const glm::dmat4 m = glm::translate(glm::dmat4(1.0), glm::dvec3(0, 0, -5)) *
                       glm::scale(glm::dmat4(1.0), glm::dvec3(2.0));
  const glm::dvec4 on = m * glm::dvec4(3, 4, -1, 1);
  const glm::dvec4 in = m * glm::dvec4(3, 4, 0, 1);
  EXPECT_NEAR(glm::dot(p, on), 0.0, 1e-12);
  EXPECT_NEAR(glm::dot(p, in), 1.0, 1e-12);  // same value as in object space
  EXPECT_EQ(ctx.error, GL_NO_ERROR);
}

TEST(StateClipPlane, ErrorsAndSingularModelview) {
  Context ctx({});
  clipPlane(ctx, GL_CLIP_PLANE0 + kMaxClipPlanes, {1, 0, 0, 0});
  EXPECT_EQ(ctx.error, GL_INVALID_ENUM);
  ctx.error = GL_NO_ERROR;
  begin(ctx, GL_LINES);
  clipPlane(ctx, GL_CLIP_PLANE0, {1, 0, 0, 0});
  EXPECT_EQ(ctx.error, GL_INVALID_OPERATION);
  end(ctx);
  EXPECT_EQ(ctx.transform.clipPlaneEye[0], glm::dvec4(0));
  scale(ctx, 0, 1, 1);  // singular
  clipPlane(ctx, GL_CLIP_PLANE1, {1, 2, 3, 4});
  const glm::dvec4 p = ctx.transform.clipPlaneEye[1];
  for (int i = 0; i < 4; ++i) EXPECT_TRUE(std::isfinite(p[i]));
}

}  // namespace
}  // namespace softgl::state
