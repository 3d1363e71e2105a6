// gluSphere: a sphere around the origin, divided into slices around z and
// stacks from +z (stack edge 0) to -z (stack edge `stacks`).
#include <numbers>

#include "glu/angle_table.hpp"
#include "glu/quadric_geometry.hpp"

namespace softgl::glu {
namespace {

constexpr double kPi = std::numbers::pi;

struct Sphere {
  const QuadricStyle& style;
  Emitter& out;
  float radius;
  int slices, stacks;
  AngleTable around;       // slice directions, unit
  AngleTable flatAround;   // slice face centres, unit
  AngleTable rings;        // radius * (sin, cos) of each stack edge
  AngleTable smoothPolar;  // (sin, cos) of each stack edge, signed by orientation
  AngleTable flatPolar;    // (sin, cos) of the band above each stack edge, signed

  bool outside() const { return style.orientation == GLU_OUTSIDE; }
  void point(int i, int j) {
    out.vertex(rings.sin[j] * around.sin[i], rings.sin[j] * around.cos[i], rings.cos[j]);
  }
  void texturedPoint(int i, int j) {
    if (style.texture)
      out.texCoord(1.0f - static_cast<float>(i) / static_cast<float>(slices),
                   1.0f - static_cast<float>(j) / static_cast<float>(stacks));
    point(i, j);
  }
  // Normal from a slice table entry and a polar (sin, cos) pair.
  void normal(const AngleTable& a, int i, float polarSin, float polarCos) {
    out.normal(a.sin[i] * polarSin, a.cos[i] * polarSin, polarCos);
  }

  // A pole cap as a triangle fan: apex at z = apexZ, rim on stack edge `rim`,
  // counterclockwise seen from the side the normals point to. With flat
  // normals the face normal is set before each triangle's last vertex.
  void cap(float apexZ, int rim, int flatBand, bool descending) {
    const float pSmoothSin = smoothPolar.sin[rim], pSmoothCos = smoothPolar.cos[rim];
    const float pFlatSin = flatPolar.sin[flatBand], pFlatCos = flatPolar.cos[flatBand];
    if (style.normals == GLU_SMOOTH) {
      // The apex normal. The classic libGLU takes the -z pole's slice entry
      // at index `stacks` (it is scaled by sin(pi), about 1e-8); do the same
      // where that index exists, so the stream stays bit-identical.
      const int pole = apexZ > 0.0f ? 0 : stacks;
      normal(around, pole <= slices ? pole : 0, smoothPolar.sin[pole], smoothPolar.cos[pole]);
    }
    out.begin(GL_TRIANGLE_FAN);
    out.vertex(0.0f, 0.0f, apexZ);
    for (int k = 0; k <= slices; ++k) {
      const int i = descending ? slices - k : k;
      if (style.normals == GLU_SMOOTH) normal(around, i, pSmoothSin, pSmoothCos);
      if (style.normals == GLU_FLAT) {
        if (!descending)
          normal(flatAround, i, pFlatSin, pFlatCos);
        else if (i != slices)
          normal(flatAround, i + 1, pFlatSin, pFlatCos);
      }
      point(i, rim);
    }
    out.end();
  }

  void fill() {
    int first = 0, last = stacks;
    // Without texture coordinates the poles are fans; with them every pole
    // vertex needs its own s, so the caps stay quad strips.
    if (!style.texture) {
      first = 1;
      last = stacks - 1;
      cap(radius, 1, 1, outside());
      cap(-radius, stacks - 1, stacks, !outside());
    }
    for (int j = first; j < last; ++j) {
      // Each column gives the vertex on edge j + 1 then on edge j (outside),
      // or the reverse (inside).
      const int a = outside() ? j + 1 : j;
      const int b = outside() ? j : j + 1;
      out.begin(GL_QUAD_STRIP);
      for (int i = 0; i <= slices; ++i) {
        if (style.normals == GLU_SMOOTH) normal(around, i, smoothPolar.sin[a], smoothPolar.cos[a]);
        texturedPoint(i, a);
        if (style.normals == GLU_SMOOTH) normal(around, i, smoothPolar.sin[b], smoothPolar.cos[b]);
        if (style.normals == GLU_FLAT)
          normal(flatAround, i, flatPolar.sin[j + 1], flatPolar.cos[j + 1]);
        texturedPoint(i, b);
      }
      out.end();
    }
  }
  void points() {
    out.begin(GL_POINTS);
    for (int j = 0; j <= stacks; ++j)
      for (int i = 0; i < slices; ++i) {
        if (style.normals != GLU_NONE) normal(around, i, smoothPolar.sin[j], smoothPolar.cos[j]);
        texturedPoint(i, j);
      }
    out.end();
  }
  // Silhouettes of a sphere are drawn as its full wireframe, as in the classic libGLU.
  void lines() {
    for (int j = 1; j < stacks; ++j) {
      out.begin(GL_LINE_STRIP);
      for (int i = 0; i <= slices; ++i) {
        if (style.normals != GLU_NONE)
          normal(style.normals == GLU_FLAT ? flatAround : around, i, smoothPolar.sin[j],
                 smoothPolar.cos[j]);
        texturedPoint(i, j);
      }
      out.end();
    }
    for (int i = 0; i < slices; ++i) {
      out.begin(GL_LINE_STRIP);
      for (int j = 0; j <= stacks; ++j) {
        const AngleTable& polar = style.normals == GLU_FLAT ? flatPolar : smoothPolar;
        if (style.normals != GLU_NONE) normal(around, i, polar.sin[j], polar.cos[j]);
        texturedPoint(i, j);
      }
      out.end();
    }
  }
};

}  // namespace

GLenum emitSphere(const QuadricStyle& style, Emitter& out, double radius, int slices, int stacks) {
  slices = clampDivisions(slices);
  stacks = clampDivisions(stacks);
  if (slices < 2 || stacks < 1 || radius < 0.0) return GLU_INVALID_VALUE;

  const bool inside = style.orientation == GLU_INSIDE;
  AngleTable rings = AngleTable::evenly(stacks, 0.0, kPi, 0.0, radius);
  rings.sin[0] = 0.0f;  // the poles are exact points
  rings.sin[stacks] = 0.0f;
  AngleTable smoothPolar = AngleTable::evenly(stacks, 0.0, kPi);
  AngleTable flatPolar = AngleTable::evenly(stacks, 0.0, kPi, -0.5);
  Sphere s{style,
           out,
           static_cast<float>(radius),
           slices,
           stacks,
           AngleTable::evenly(slices, 0.0, 2.0 * kPi).closed(slices),
           AngleTable::evenly(slices, 0.0, 2.0 * kPi, -0.5).closed(slices),
           rings,
           inside ? smoothPolar.negated() : smoothPolar,
           inside ? flatPolar.negated() : flatPolar};
  switch (style.drawStyle) {
    case GLU_FILL:
      s.fill();
      break;
    case GLU_POINT:
      s.points();
      break;
    case GLU_LINE:
    case GLU_SILHOUETTE:
      s.lines();
      break;
    default:
      break;
  }
  return GL_NO_ERROR;
}

}  // namespace softgl::glu
