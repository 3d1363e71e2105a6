// gluCylinder: a cone frustum along +z from z = 0 (baseRadius) to z = height
// (topRadius), divided into slices around z and stacks along it.
#include <cmath>
#include <numbers>

#include "glu/angle_table.hpp"
#include "glu/quadric_geometry.hpp"

namespace softgl::glu {
namespace {

constexpr double kTurn = 2.0 * std::numbers::pi;

struct Cylinder {
  const QuadricStyle& style;
  Emitter& out;
  double baseRadius;
  float deltaRadius;
  double height;
  int slices, stacks;
  AngleTable around;    // vertex directions
  AngleTable smoothXY;  // xy of the normal at each vertex column
  AngleTable flatXY;    // xy of the normal of the face ending at each column
  float zNormal;

  float z(int j) const { return static_cast<float>(j * height / stacks); }
  float radius(int j) const {
    const float fraction = static_cast<float>(j) / static_cast<float>(stacks);
    return static_cast<float>(baseRadius - static_cast<double>(deltaRadius * fraction));
  }
  float s(int i) const { return 1.0f - static_cast<float>(i) / static_cast<float>(slices); }
  float t(int j) const { return static_cast<float>(j) / static_cast<float>(stacks); }

  void vertex(int i, int j) {
    if (style.texture) out.texCoord(s(i), t(j));
    out.vertex(radius(j) * around.sin[i], radius(j) * around.cos[i], z(j));
  }
  // The normal of column i as the draw style wants it (flat: the face's).
  void columnNormal(int i) {
    if (style.normals == GLU_FLAT) out.normal(flatXY.sin[i], flatXY.cos[i], zNormal);
    if (style.normals == GLU_SMOOTH) out.normal(smoothXY.sin[i], smoothXY.cos[i], zNormal);
  }
  void smoothNormal(int i) {
    if (style.normals != GLU_NONE) out.normal(smoothXY.sin[i], smoothXY.cos[i], zNormal);
  }

  void fill() {
    // Cones keep the quad strip (one triangle of the apex quad is degenerate)
    // because a fan cannot give the apex a different normal per face.
    for (int j = 0; j < stacks; ++j) {
      out.begin(GL_QUAD_STRIP);
      for (int i = 0; i <= slices; ++i) {
        columnNormal(i);
        const bool outside = style.orientation == GLU_OUTSIDE;
        vertex(i, outside ? j : j + 1);
        vertex(i, outside ? j + 1 : j);
      }
      out.end();
    }
  }
  void points() {
    out.begin(GL_POINTS);
    for (int i = 0; i < slices; ++i) {
      smoothNormal(i);
      for (int j = 0; j <= stacks; ++j) vertex(i, j);
    }
    out.end();
  }
  void ring(int j) {
    out.begin(GL_LINE_STRIP);
    for (int i = 0; i <= slices; ++i) {
      columnNormal(i);
      vertex(i, j);
    }
    out.end();
  }
  void outline() {
    for (int j = 0; j <= stacks; j += stacks) ring(j);
    for (int i = 0; i < slices; ++i) {
      smoothNormal(i);
      out.begin(GL_LINE_STRIP);
      for (int j = 0; j <= stacks; ++j) vertex(i, j);
      out.end();
    }
  }
  void lines() {
    for (int j = 1; j < stacks; ++j) ring(j);
    outline();
  }
};

}  // namespace

GLenum emitCylinder(const QuadricStyle& style, Emitter& out, double baseRadius, double topRadius,
                    double height, int slices, int stacks) {
  slices = clampDivisions(slices);
  if (slices < 2 || stacks < 1 || baseRadius < 0.0 || topRadius < 0.0 || height < 0.0)
    return GLU_INVALID_VALUE;
  const auto deltaRadius = static_cast<float>(baseRadius - topRadius);
  const auto length = static_cast<float>(
      std::sqrt(static_cast<double>(deltaRadius * deltaRadius) + height * height));
  if (length == 0.0f) return GLU_INVALID_VALUE;

  // The side's normal leans by the slope of the cone. Inward normals are the
  // exact negation (the classic libGLU keeps +z there, wrong for cones).
  const bool inside = style.orientation == GLU_INSIDE;
  const float ratio = static_cast<float>(height / static_cast<double>(length));
  const float zNormal = (inside ? -deltaRadius : deltaRadius) / length;
  const double xyScale = inside ? -static_cast<double>(ratio) : static_cast<double>(ratio);
  Cylinder c{style,
             out,
             baseRadius,
             deltaRadius,
             height,
             slices,
             stacks,
             AngleTable::evenly(slices, 0.0, kTurn).closed(slices),
             AngleTable::evenly(slices, 0.0, kTurn, 0.0, xyScale).closed(slices),
             AngleTable::evenly(slices, 0.0, kTurn, -0.5, xyScale).closed(slices),
             zNormal};
  switch (style.drawStyle) {
    case GLU_FILL:
      c.fill();
      break;
    case GLU_POINT:
      c.points();
      break;
    case GLU_LINE:
      c.lines();
      break;
    case GLU_SILHOUETTE:
      c.outline();
      break;
    default:
      break;
  }
  return GL_NO_ERROR;
}

}  // namespace softgl::glu
