// gluPartialDisk (and gluDisk): an annulus in the z = 0 plane, divided into
// slices around z and loops from the outer edge inwards. Angles run clockwise
// from +y (x = r sin a, y = r cos a), as GLU 1.3 §6.7 specifies.
#include <numbers>

#include "glu/angle_table.hpp"
#include "glu/quadric_geometry.hpp"

namespace softgl::glu {
namespace {

struct Disk {
  const QuadricStyle& style;
  Emitter& out;
  double inner, outer;
  float deltaRadius;
  int slices, loops;
  AngleTable around;

  // Loop j runs from the outer edge (j = 0) to the inner one (j = loops).
  float radius(int j) const {
    const float fraction = static_cast<float>(j) / static_cast<float>(loops);
    return static_cast<float>(outer - static_cast<double>(deltaRadius * fraction));
  }
  void vertexAt(int i, float r) {
    if (style.texture) {
      // The texture square [0,1]^2 is mapped onto the outer radius.
      const auto scale = static_cast<float>(static_cast<double>(r) / outer / 2.0);
      out.texCoord(scale * around.sin[i] + 0.5f, scale * around.cos[i] + 0.5f);
    }
    out.vertex(r * around.sin[i], r * around.cos[i], 0.0f);
  }
  void vertex(int i, int j) { vertexAt(i, radius(j)); }

  void fill() {
    const bool outside = style.orientation == GLU_OUTSIDE;
    int bands = loops;
    if (inner == 0.0) {
      // The innermost loop closes at the centre: a fan, counterclockwise as
      // seen from the side the normal points to.
      bands = loops - 1;
      out.begin(GL_TRIANGLE_FAN);
      if (style.texture) out.texCoord(0.5f, 0.5f);
      out.vertex(0.0f, 0.0f, 0.0f);
      for (int k = 0; k <= slices; ++k) vertex(outside ? slices - k : k, loops - 1);
      out.end();
    }
    for (int j = 0; j < bands; ++j) {
      out.begin(GL_QUAD_STRIP);
      for (int i = 0; i <= slices; ++i) {
        vertex(i, outside ? j : j + 1);
        vertex(i, outside ? j + 1 : j);
      }
      out.end();
    }
  }
  void points(int spokes) {
    out.begin(GL_POINTS);
    for (int i = 0; i < spokes; ++i)
      for (int j = 0; j <= loops; ++j) vertex(i, j);
    out.end();
  }
  void ring(int j) {
    out.begin(GL_LINE_STRIP);
    for (int i = 0; i <= slices; ++i) vertex(i, j);
    out.end();
  }
  void spoke(int i) {
    out.begin(GL_LINE_STRIP);
    for (int j = 0; j <= loops; ++j) vertex(i, j);
    out.end();
  }
  void lines(int spokes) {
    if (inner == outer) {
      // A zero-width annulus is one circle, textured across the whole square.
      out.begin(GL_LINE_STRIP);
      for (int i = 0; i <= slices; ++i) {
        if (style.texture) out.texCoord(around.sin[i] / 2.0f + 0.5f, around.cos[i] / 2.0f + 0.5f);
        out.vertex(static_cast<float>(inner * static_cast<double>(around.sin[i])),
                   static_cast<float>(inner * static_cast<double>(around.cos[i])), 0.0f);
      }
      out.end();
      return;
    }
    for (int j = 0; j <= loops; ++j) ring(j);
    for (int i = 0; i < spokes; ++i) spoke(i);
  }
  void outline(bool partial) {
    if (partial) {
      spoke(0);
      spoke(slices);
    }
    ring(0);
    if (inner != outer) ring(loops);
  }
};

}  // namespace

GLenum emitPartialDisk(const QuadricStyle& style, Emitter& out, double innerRadius,
                       double outerRadius, int slices, int loops, double startDegrees,
                       double sweepDegrees) {
  slices = clampDivisions(slices);
  if (slices < 2 || loops < 1 || outerRadius <= 0.0 || innerRadius < 0.0 ||
      innerRadius > outerRadius)
    return GLU_INVALID_VALUE;
  // Sweeps beyond a full turn are a full turn; a negative sweep runs the same
  // arc from its other end.
  if (sweepDegrees < -360.0 || sweepDegrees > 360.0) sweepDegrees = 360.0;
  if (sweepDegrees < 0.0) {
    startDegrees += sweepDegrees;
    sweepDegrees = -sweepDegrees;
  }
  const bool full = sweepDegrees == 360.0;
  const double start = static_cast<float>(startDegrees / 180.0 * std::numbers::pi);
  AngleTable around = AngleTable::evenly(slices, start, std::numbers::pi * sweepDegrees / 180.0);
  if (full) around.closed(slices);

  if (style.normals != GLU_NONE)
    out.normal(0.0f, 0.0f, style.orientation == GLU_OUTSIDE ? 1.0f : -1.0f);
  Disk d{style,  out,   innerRadius, outerRadius, static_cast<float>(outerRadius - innerRadius),
         slices, loops, around};
  // A partial disk has one more spoke than slices: both ends of the arc.
  const int spokes = full ? slices : slices + 1;
  switch (style.drawStyle) {
    case GLU_FILL:
      d.fill();
      break;
    case GLU_POINT:
      d.points(spokes);
      break;
    case GLU_LINE:
      d.lines(spokes);
      break;
    case GLU_SILHOUETTE:
      d.outline(!full);
      break;
    default:
      break;
  }
  return GL_NO_ERROR;
}

}  // namespace softgl::glu
