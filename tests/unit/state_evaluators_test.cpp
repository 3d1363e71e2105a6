// Evaluators: Bernstein evaluation of maps, grids and meshes, errors, and
// that evaluation leaves the current values alone.
#include <array>
#include <vector>

#include <gtest/gtest.h>

#include "state/core/enables.hpp"
#include "state/lists/evaluators.hpp"
#include "state/select_feedback/render_mode.hpp"
#include "state/vertex/immediate_input.hpp"

namespace softgl::state {
namespace {

TEST(StateEvaluators, CubicCurveAndCurrentValues) {
  Context ctx({});
  // x(t) = t^3 scaled: control points 0, 0, 0, 8 -> 8 t^3 on [2, 4].
  const std::vector<float> pts = {0, 0, 0, 0, 0, 0, 0, 0, 0, 8, 8, 8};
  map1(ctx, GL_MAP1_VERTEX_3, 2, 4, 3, 4, pts);
  setEnabled(ctx, GL_MAP1_VERTEX_3, true);
  map1(ctx, GL_MAP1_COLOR_4, 2, 4, 4, 2, {0, 0, 0, 0, 1, 1, 1, 1});
  setEnabled(ctx, GL_MAP1_COLOR_4, true);
  color(ctx, 0.5f, 0.5f, 0.5f, 0.5f);
  begin(ctx, GL_POINTS);
  evalCoord1(ctx, 3.0);  // t = 0.5
  ASSERT_EQ(ctx.batch.size(), 1u);
  EXPECT_FLOAT_EQ(ctx.batch.position[0].x, 1.0f);
  EXPECT_FLOAT_EQ(ctx.batch.color[0].r, 0.5f);
  evalCoord1(ctx, 4.0);
  EXPECT_FLOAT_EQ(ctx.batch.position[1].y, 8.0f);
  EXPECT_FLOAT_EQ(ctx.batch.color[1].g, 1.0f);
  end(ctx);
  EXPECT_EQ(ctx.current.color, glm::vec4(0.5f));
  EXPECT_EQ(ctx.error, GL_NO_ERROR);
}

TEST(StateEvaluators, AutoNormalOfAPlane) {
  Context ctx({});
  // The plane z = 0 spanned by u along x and v along y: normal +z.
  map2(ctx, GL_MAP2_VERTEX_3, 0, 1, 3, 2, 0, 1, 6, 2, {0, 0, 0, 0, 2, 0, 2, 0, 0, 2, 2, 0});
  setEnabled(ctx, GL_MAP2_VERTEX_3, true);
  setEnabled(ctx, GL_AUTO_NORMAL, true);
  begin(ctx, GL_POINTS);
  evalCoord2(ctx, 0.5, 0.25);
  end(ctx);
  ASSERT_EQ(ctx.batch.size(), 0u);  // drawn and cleared at end
  mapGrid2(ctx, 1, 0, 1, 1, 0, 1);
  begin(ctx, GL_POINTS);
  evalPoint2(ctx, 1, 0);
  EXPECT_FLOAT_EQ(ctx.batch.position[0].x, 2.0f);
  EXPECT_FLOAT_EQ(ctx.batch.position[0].y, 0.0f);
  EXPECT_EQ(ctx.batch.normal[0], glm::vec3(0, 0, 1));
  end(ctx);
}

TEST(StateEvaluators, Errors) {
  Context ctx({});
  map1(ctx, GL_MAP1_VERTEX_3, 0, 1, 3, 0, {});
  EXPECT_EQ(ctx.error, GL_INVALID_VALUE);
  ctx.error = GL_NO_ERROR;
  map1(ctx, GL_MAP2_VERTEX_3, 0, 1, 3, 1, {0, 0, 0});
  EXPECT_EQ(ctx.error, GL_INVALID_ENUM);
  ctx.error = GL_NO_ERROR;
  EXPECT_TRUE(copyMap1Points(GL_MAP1_VERTEX_3, 2, 2, std::array<float, 6>{}.data()).empty());
  mapGrid1(ctx, 0, 0, 1);
  EXPECT_EQ(ctx.error, GL_INVALID_VALUE);
  ctx.error = GL_NO_ERROR;
  evalMesh2(ctx, GL_POLYGON, 0, 1, 0, 1);
  EXPECT_EQ(ctx.error, GL_INVALID_ENUM);
  ctx.error = GL_NO_ERROR;
  EXPECT_TRUE(getMap(ctx, GL_MAP1_VERTEX_3, GL_MAP1_VERTEX_3).empty());
  EXPECT_EQ(ctx.error, GL_INVALID_ENUM);
  ctx.error = GL_NO_ERROR;
  const std::vector<double> init = getMap(ctx, GL_MAP1_VERTEX_4, GL_COEFF);
  EXPECT_EQ(init, (std::vector<double>{0, 0, 0, 1}));
}

// Count of each token in a GL_2D feedback buffer of lines and triangles.
std::array<int, 3> countTokens(const std::vector<GLfloat>& buf, GLint n) {
  std::array<int, 3> c{};  // LINE_RESET, LINE, POLYGON
  for (GLint i = 0; i < n;) {
    const auto t = static_cast<GLenum>(buf[std::size_t(i)]);
    if (t == GL_POLYGON_TOKEN) {
      ++c[2];
      i += 2 + 2 * GLint(buf[std::size_t(i) + 1]);
    } else {
      ++c[t == GL_LINE_RESET_TOKEN ? 0 : 1];
      i += 5;
    }
  }
  return c;
}

TEST(StateEvaluators, HugeMeshesDrawInBoundedBatches) {
  Context ctx({});
  map1(ctx, GL_MAP1_VERTEX_3, 0, 1, 3, 2, {-0.9f, 0, 0, 0.9f, 0.5f, 0});
  setEnabled(ctx, GL_MAP1_VERTEX_3, true);
  mapGrid1(ctx, 10000, 0, 1);
  std::vector<GLfloat> buf(200000);
  feedbackBuffer(ctx, GLsizei(buf.size()), GL_2D, buf.data());
  renderMode(ctx, GL_FEEDBACK);
  evalMesh1(ctx, GL_LINE, 0, 10000);
  GLint n = renderMode(ctx, GL_RENDER);
  // One strip: its first segment resets the stipple, the other 9999 continue it.
  EXPECT_EQ(n, 10000 * 5);
  EXPECT_EQ(countTokens(buf, n), (std::array<int, 3>{1, 9999, 0}));
  EXPECT_LE(ctx.batch.position.capacity(), 4096u);

  map2(ctx, GL_MAP2_VERTEX_3, 0, 1, 3, 2, 0, 1, 6, 2,
       {-0.9f, -0.9f, 0, 0.9f, -0.9f, 0, -0.9f, 0.9f, 0, 0.9f, 0.9f, 0});
  setEnabled(ctx, GL_MAP2_VERTEX_3, true);
  mapGrid2(ctx, 6000, 0, 1, 1, 0, 1);
  renderMode(ctx, GL_FEEDBACK);
  evalMesh2(ctx, GL_FILL, 0, 6000, 0, 1);  // 6000 quads in one strip
  n = renderMode(ctx, GL_RENDER);
  EXPECT_EQ(countTokens(buf, n), (std::array<int, 3>{0, 0, 12000}));
  EXPECT_LE(ctx.batch.position.capacity(), 4096u);
  EXPECT_EQ(ctx.error, GL_NO_ERROR);
}

}  // namespace
}  // namespace softgl::state
