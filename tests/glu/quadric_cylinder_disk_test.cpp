// gluCylinder, gluDisk and gluPartialDisk vertex streams.
#include <gtest/gtest.h>

#include <cmath>

#include "recording_emitter.hpp"

namespace softgl::glu::test {
namespace {

constexpr double kBase = 1.0, kTop = 0.5, kHeight = 2.0;
constexpr int kSlices = 12, kStacks = 3;

RecordingEmitter cylinder(const QuadricStyle& style) {
  RecordingEmitter rec;
  EXPECT_EQ(emitCylinder(style, rec, kBase, kTop, kHeight, kSlices, kStacks),
            static_cast<GLenum>(GL_NO_ERROR));
  EXPECT_FALSE(rec.nested);
  return rec;
}

TEST(GluCylinder, FillIsOneQuadStripPerStack) {
  const RecordingEmitter rec = cylinder({});
  EXPECT_EQ(rec.count(GL_QUAD_STRIP), kStacks);
  EXPECT_EQ(rec.vertexCount(), static_cast<std::size_t>(kStacks * 2 * (kSlices + 1)));
  for (const auto& p : rec.primitives)
    for (const auto& v : p.vertices) {
      EXPECT_GE(v.position.z, 0.0f);
      EXPECT_LE(v.position.z, static_cast<float>(kHeight));
      const double expectedRadius =
          kBase + (kTop - kBase) * static_cast<double>(v.position.z) / kHeight;
      EXPECT_NEAR(std::hypot(v.position.x, v.position.y), expectedRadius, 1e-5);
    }
}

TEST(GluCylinder, SmoothNormalsAreUnitAndPerpendicularToTheSlant) {
  for (GLenum orientation : {GLU_OUTSIDE, GLU_INSIDE}) {
    QuadricStyle style;
    style.orientation = orientation;
    const float sign = orientation == GLU_OUTSIDE ? 1.0f : -1.0f;
    const auto slope = static_cast<float>((kTop - kBase) / kHeight);
    for (const auto& p : cylinder(style).primitives)
      for (const auto& v : p.vertices) {
        const glm::vec3 radial = glm::normalize(glm::vec3(v.position.x, v.position.y, 0.0f));
        const glm::vec3 along = radial * slope + glm::vec3(0.0f, 0.0f, 1.0f);
        EXPECT_NEAR(glm::length(v.normal), 1.0f, 1e-5f);
        EXPECT_NEAR(glm::dot(v.normal, along), 0.0f, 1e-5f);  // also for INSIDE (exact negation)
        EXPECT_GT(sign * glm::dot(v.normal, radial), 0.0f);
      }
  }
}

TEST(GluCylinder, TrianglesFaceTheNormalsSide) {
  for (GLenum orientation : {GLU_OUTSIDE, GLU_INSIDE}) {
    QuadricStyle style;
    style.orientation = orientation;
    const auto triangles = cylinder(style).triangles();
    EXPECT_EQ(triangles.size(), static_cast<std::size_t>(2 * kSlices * kStacks));
    for (const Triangle& t : triangles) {
      const glm::vec3 radial = t.a.position * glm::vec3(1, 1, 0);
      const float sign = orientation == GLU_OUTSIDE ? 1.0f : -1.0f;
      EXPECT_GT(sign * glm::dot(t.faceNormal(), radial), 0.0f);
    }
  }
}

TEST(GluCylinder, TextureCoordinatesWrapAroundAndUp) {
  QuadricStyle style;
  style.texture = true;
  for (const auto& p : cylinder(style).primitives)
    for (std::size_t k = 0; k < p.vertices.size(); ++k) {
      const auto& v = p.vertices[k];
      EXPECT_NEAR(v.texCoord.t, v.position.z / static_cast<float>(kHeight), 1e-6f);
      EXPECT_NEAR(v.texCoord.s, 1.0f - static_cast<float>(k / 2) / kSlices, 1e-6f);
    }
}

TEST(GluCylinder, LineAndSilhouetteOutlines) {
  QuadricStyle style;
  style.drawStyle = GLU_LINE;
  EXPECT_EQ(cylinder(style).count(GL_LINE_STRIP), (kStacks + 1) + kSlices);
  style.drawStyle = GLU_SILHOUETTE;
  EXPECT_EQ(cylinder(style).count(GL_LINE_STRIP), 2 + kSlices);
  style.drawStyle = GLU_POINT;
  EXPECT_EQ(cylinder(style).vertexCount(), static_cast<std::size_t>(kSlices * (kStacks + 1)));
}

TEST(GluCylinder, BadValuesEmitNothing) {
  for (auto [base, top, height, slices, stacks] : {std::tuple{-1.0, 1.0, 1.0, 8, 1},
                                                   {1.0, -1.0, 1.0, 8, 1},
                                                   {1.0, 1.0, -1.0, 8, 1},
                                                   {1.0, 1.0, 1.0, 1, 1},
                                                   {1.0, 1.0, 1.0, 8, 0},
                                                   {0.0, 0.0, 0.0, 8, 1}}) {
    RecordingEmitter rec;
    EXPECT_EQ(emitCylinder({}, rec, base, top, height, slices, stacks),
              static_cast<GLenum>(GLU_INVALID_VALUE));
    EXPECT_TRUE(rec.primitives.empty());
  }
}

RecordingEmitter disk(const QuadricStyle& style, double inner, double outer, int slices, int loops,
                      double start = 0.0, double sweep = 360.0) {
  RecordingEmitter rec;
  EXPECT_EQ(emitPartialDisk(style, rec, inner, outer, slices, loops, start, sweep),
            static_cast<GLenum>(GL_NO_ERROR));
  EXPECT_FALSE(rec.nested);
  return rec;
}

TEST(GluDisk, FullDiskIsAFanAndQuadStrips) {
  for (GLenum orientation : {GLU_OUTSIDE, GLU_INSIDE}) {
    QuadricStyle style;
    style.orientation = orientation;
    const RecordingEmitter rec = disk(style, 0.0, 2.0, 10, 3);
    EXPECT_EQ(rec.count(GL_TRIANGLE_FAN), 1);
    EXPECT_EQ(rec.count(GL_QUAD_STRIP), 2);
    EXPECT_EQ(rec.normalsOutsideBegin, 1);  // one normal for the whole disk
    const float sign = orientation == GLU_OUTSIDE ? 1.0f : -1.0f;
    const auto triangles = rec.triangles();
    EXPECT_EQ(triangles.size(), 10u + 2u * 2u * 10u);
    for (const Triangle& t : triangles) {
      EXPECT_EQ(t.a.normal, glm::vec3(0.0f, 0.0f, sign));
      EXPECT_GT(sign * t.faceNormal().z, 0.0f);
    }
  }
}

TEST(GluDisk, AnnulusHasNoFanAndTexturesTheOuterSquare) {
  QuadricStyle style;
  style.texture = true;
  const RecordingEmitter rec = disk(style, 0.5, 2.0, 10, 3);
  EXPECT_EQ(rec.count(GL_TRIANGLE_FAN), 0);
  EXPECT_EQ(rec.count(GL_QUAD_STRIP), 3);
  for (const auto& p : rec.primitives)
    for (const auto& v : p.vertices) {
      const float r = std::hypot(v.position.x, v.position.y);
      EXPECT_GE(r, 0.5f - 1e-5f);
      EXPECT_LE(r, 2.0f + 1e-5f);
      EXPECT_EQ(v.position.z, 0.0f);
      EXPECT_NEAR(v.texCoord.s, v.position.x / 4.0f + 0.5f, 1e-6f);
      EXPECT_NEAR(v.texCoord.t, v.position.y / 4.0f + 0.5f, 1e-6f);
    }
}

TEST(GluPartialDisk, AnglesRunClockwiseFromPlusY) {
  // 90 to 180 degrees: from +x round to -y.
  const RecordingEmitter rec = disk({}, 0.5, 1.0, 6, 1, 90.0, 90.0);
  for (const auto& v : rec.primitives.at(0).vertices) {
    EXPECT_GE(v.position.x, -1e-6f);
    EXPECT_LE(v.position.y, 1e-6f);
  }
  const auto& first = rec.primitives[0].vertices.front().position;
  EXPECT_NEAR(first.x, 1.0f, 1e-6f);
  EXPECT_NEAR(first.y, 0.0f, 1e-6f);
}

TEST(GluPartialDisk, NegativeSweepIsTheSameArcFromItsOtherEnd) {
  const RecordingEmitter forward = disk({}, 0.5, 1.0, 6, 2, 90.0, 90.0);
  const RecordingEmitter backward = disk({}, 0.5, 1.0, 6, 2, 180.0, -90.0);
  ASSERT_EQ(forward.vertexCount(), backward.vertexCount());
  for (std::size_t p = 0; p < forward.primitives.size(); ++p)
    for (std::size_t k = 0; k < forward.primitives[p].vertices.size(); ++k)
      EXPECT_EQ(forward.primitives[p].vertices[k].position,
                backward.primitives[p].vertices[k].position);
}

TEST(GluPartialDisk, OutlinesAndPoints) {
  QuadricStyle style;
  style.drawStyle = GLU_SILHOUETTE;
  EXPECT_EQ(disk(style, 0.5, 1.0, 6, 2, 0.0, 90.0).count(GL_LINE_STRIP), 4);  // 2 arcs, 2 spokes
  EXPECT_EQ(disk(style, 0.5, 1.0, 6, 2).count(GL_LINE_STRIP), 2);
  style.drawStyle = GLU_LINE;
  EXPECT_EQ(disk(style, 0.5, 1.0, 6, 2, 0.0, 90.0).count(GL_LINE_STRIP), 3 + 7);
  EXPECT_EQ(disk(style, 1.0, 1.0, 6, 2).count(GL_LINE_STRIP), 1);  // zero width: one circle
  style.drawStyle = GLU_POINT;
  EXPECT_EQ(disk(style, 0.5, 1.0, 6, 2).vertexCount(), 6u * 3u);
  EXPECT_EQ(disk(style, 0.5, 1.0, 6, 2, 0.0, 90.0).vertexCount(), 7u * 3u);
}

TEST(GluPartialDisk, BadValuesEmitNothing) {
  for (auto [inner, outer, slices, loops] : {std::tuple{0.0, 0.0, 8, 1},
                                             {-0.5, 1.0, 8, 1},
                                             {2.0, 1.0, 8, 1},
                                             {0.0, 1.0, 1, 1},
                                             {0.0, 1.0, 8, 0}}) {
    RecordingEmitter rec;
    EXPECT_EQ(emitPartialDisk({}, rec, inner, outer, slices, loops, 0.0, 360.0),
              static_cast<GLenum>(GLU_INVALID_VALUE));
    EXPECT_TRUE(rec.primitives.empty());
    EXPECT_EQ(rec.normalsOutsideBegin, 0);
  }
}

}  // namespace
}  // namespace softgl::glu::test
