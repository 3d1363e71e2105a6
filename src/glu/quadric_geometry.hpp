#pragma once
// Quadric geometry (GLU 1.3 §6) written to an Emitter, so that the GL path and
// the tests share the exact vertex stream. The primitives, vertex order,
// normals and texture coordinates follow the classic SGI libGLU (which Mesa
// ships), so that images drawn with either library match.
#include <GL/glu.h>

namespace softgl::glu {

// Receives the immediate-mode stream of one quadric.
class Emitter {
 public:
  virtual ~Emitter() = default;
  virtual void begin(GLenum mode) = 0;
  virtual void end() = 0;
  virtual void normal(float x, float y, float z) = 0;
  virtual void texCoord(float s, float t) = 0;
  virtual void vertex(float x, float y, float z) = 0;
};

// The drawing state of a quadric object (gluQuadric* setters).
struct QuadricStyle {
  GLenum drawStyle = GLU_FILL;
  GLenum normals = GLU_SMOOTH;
  GLenum orientation = GLU_OUTSIDE;
  bool texture = false;
};

// Each returns GL_NO_ERROR, or the GLU error to report (nothing is emitted then).
GLenum emitSphere(const QuadricStyle& style, Emitter& out, double radius, int slices, int stacks);
GLenum emitCylinder(const QuadricStyle& style, Emitter& out, double baseRadius, double topRadius,
                    double height, int slices, int stacks);
GLenum emitPartialDisk(const QuadricStyle& style, Emitter& out, double innerRadius,
                       double outerRadius, int slices, int loops, double startDegrees,
                       double sweepDegrees);

}  // namespace softgl::glu
