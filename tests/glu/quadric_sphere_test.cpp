// gluSphere's vertex stream, through the emitter seam the GL path shares.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "recording_emitter.hpp"

namespace softgl::glu::test {
namespace {

constexpr float kRadius = 2.0f;
constexpr int kSlices = 16;
constexpr int kStacks = 8;

RecordingEmitter sphere(const QuadricStyle& style, int slices = kSlices, int stacks = kStacks) {
  RecordingEmitter rec;
  EXPECT_EQ(emitSphere(style, rec, kRadius, slices, stacks), static_cast<GLenum>(GL_NO_ERROR));
  EXPECT_FALSE(rec.nested);
  EXPECT_FALSE(rec.open);
  return rec;
}

TEST(GluSphere, FillWithoutTextureHasFanCapsAndQuadStripBands) {
  const RecordingEmitter rec = sphere({});
  EXPECT_EQ(rec.count(GL_TRIANGLE_FAN), 2);
  EXPECT_EQ(rec.count(GL_QUAD_STRIP), kStacks - 2);
  ASSERT_EQ(rec.primitives.size(), static_cast<std::size_t>(kStacks));
  for (const auto& p : rec.primitives) {
    const std::size_t expected = p.mode == GL_TRIANGLE_FAN ? kSlices + 2 : 2 * (kSlices + 1);
    EXPECT_EQ(p.vertices.size(), expected);
  }
  // The fans' apexes are the poles, +z first.
  EXPECT_FLOAT_EQ(rec.primitives[0].vertices[0].position.z, kRadius);
  EXPECT_FLOAT_EQ(rec.primitives[1].vertices[0].position.z, -kRadius);
}

TEST(GluSphere, VerticesLieOnTheSphereWithRadialSmoothNormals) {
  for (GLenum orientation : {GLU_OUTSIDE, GLU_INSIDE}) {
    QuadricStyle style;
    style.orientation = orientation;
    const float sign = orientation == GLU_OUTSIDE ? 1.0f : -1.0f;
    for (const auto& p : sphere(style).primitives)
      for (const auto& v : p.vertices) {
        EXPECT_NEAR(glm::length(v.position), kRadius, 1e-5f);
        const glm::vec3 expected = sign * v.position / kRadius;
        EXPECT_NEAR(glm::distance(v.normal, expected), 0.0f, 1e-5f);
      }
  }
}

TEST(GluSphere, TrianglesFaceTheNormalsSide) {
  for (bool texture : {false, true})
    for (GLenum orientation : {GLU_OUTSIDE, GLU_INSIDE}) {
      QuadricStyle style;
      style.orientation = orientation;
      style.texture = texture;
      int faces = 0;
      for (const Triangle& t : sphere(style).triangles()) {
        const glm::vec3 n = t.faceNormal();
        if (glm::length(n) < 1e-6f) continue;  // a pole quad's degenerate half
        const glm::vec3 centroid = (t.a.position + t.b.position + t.c.position) / 3.0f;
        const float facing = glm::dot(n, centroid) * (orientation == GLU_OUTSIDE ? 1.0f : -1.0f);
        EXPECT_GT(facing, 0.0f);
        ++faces;
      }
      EXPECT_EQ(faces, 2 * kSlices * (kStacks - 1));
    }
}

TEST(GluSphere, FlatNormalsSitOnEachFacesProvokingVertex) {
  QuadricStyle style;
  style.normals = GLU_FLAT;
  const RecordingEmitter rec = sphere(style);
  int checked = 0;
  for (const auto& p : rec.primitives) {
    const auto& v = p.vertices;
    // The provoking vertex (GL 1.5 Table 2.5): the last of each triangle of a
    // fan, the fourth of each quad of a strip.
    const bool fan = p.mode == GL_TRIANGLE_FAN;
    for (std::size_t i = fan ? 2 : 3; i < v.size(); i += fan ? 1 : 2) {
      const glm::vec3 centre =
          fan ? (v[0].position + v[i - 1].position + v[i].position) / 3.0f
              : (v[i - 3].position + v[i - 2].position + v[i - 1].position + v[i].position) / 4.0f;
      EXPECT_NEAR(glm::length(v[i].normal), 1.0f, 1e-5f);
      EXPECT_GT(glm::dot(v[i].normal, glm::normalize(centre)), 0.99f);
      ++checked;
    }
  }
  EXPECT_EQ(checked, kSlices * kStacks);
}

TEST(GluSphere, TextureCoordinatesFollowLongitudeAndLatitude) {
  QuadricStyle style;
  style.texture = true;
  const RecordingEmitter rec = sphere(style);
  EXPECT_EQ(rec.count(GL_QUAD_STRIP), kStacks);  // no fans: every pole vertex has its own s
  EXPECT_EQ(rec.count(GL_TRIANGLE_FAN), 0);
  for (const auto& p : rec.primitives)
    for (const auto& v : p.vertices) {
      // t runs from 1 at +z to 0 at -z with the polar angle.
      const float polar = std::acos(std::clamp(v.position.z / kRadius, -1.0f, 1.0f));
      EXPECT_NEAR(v.texCoord.t, 1.0f - polar / std::numbers::pi_v<float>, 1e-5f);
      EXPECT_GE(v.texCoord.s, 0.0f);
      EXPECT_LE(v.texCoord.s, 1.0f);
    }
}

TEST(GluSphere, PointsAndLinesCounts) {
  QuadricStyle style;
  style.drawStyle = GLU_POINT;
  RecordingEmitter rec = sphere(style);
  ASSERT_EQ(rec.primitives.size(), 1u);
  EXPECT_EQ(rec.primitives[0].mode, static_cast<GLenum>(GL_POINTS));
  EXPECT_EQ(rec.vertexCount(), static_cast<std::size_t>((kStacks + 1) * kSlices));

  for (GLenum lines : {GLU_LINE, GLU_SILHOUETTE}) {
    style.drawStyle = lines;
    rec = sphere(style);
    EXPECT_EQ(rec.count(GL_LINE_STRIP), (kStacks - 1) + kSlices);
    EXPECT_EQ(rec.vertexCount(),
              static_cast<std::size_t>((kStacks - 1) * (kSlices + 1) + kSlices * (kStacks + 1)));
  }
}

TEST(GluSphere, BadValuesEmitNothing) {
  for (auto [radius, slices, stacks] : {std::tuple{-1.0, 8, 8}, {1.0, 1, 8}, {1.0, 8, 0}}) {
    RecordingEmitter rec;
    EXPECT_EQ(emitSphere({}, rec, radius, slices, stacks), static_cast<GLenum>(GLU_INVALID_VALUE));
    EXPECT_TRUE(rec.primitives.empty());
    EXPECT_EQ(rec.normalsOutsideBegin, 0);
  }
}

TEST(GluSphere, DivisionsAreClampedLikeTheClassicLibrary) {
  const RecordingEmitter rec = sphere({}, 1000, 1000);
  EXPECT_EQ(rec.count(GL_QUAD_STRIP), 239 - 2);
  EXPECT_EQ(rec.primitives[0].vertices.size(), static_cast<std::size_t>(239 + 2));
}

}  // namespace
}  // namespace softgl::glu::test
