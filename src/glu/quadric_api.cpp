// The quadric entry points of GLU 1.3 §6. Errors go to the quadric's
// GLU_ERROR callback (there is no GLU error state to query).
#include <initializer_list>
#include <new>

#include "glu/gl_emitter.hpp"
#include "glu/quadric_geometry.hpp"

// The object behind the opaque GLUquadric handle of <GL/glu.h>.
class GLUquadric {
 public:
  softgl::glu::QuadricStyle style;
  void(GLAPIENTRY* errorCallback)(GLenum) = nullptr;

  void error(GLenum code) const {
    if (errorCallback) errorCallback(code);
  }
  void report(GLenum code) const {
    if (code != GL_NO_ERROR) error(code);
  }
};

namespace {

bool oneOf(GLenum value, std::initializer_list<GLenum> allowed) {
  for (GLenum a : allowed)
    if (value == a) return true;
  return false;
}

}  // namespace

extern "C" {

GLAPI GLUquadric* GLAPIENTRY gluNewQuadric(void) {
  return new (std::nothrow) GLUquadric;
}

GLAPI void GLAPIENTRY gluDeleteQuadric(GLUquadric* quad) {
  delete quad;
}

GLAPI void GLAPIENTRY gluQuadricCallback(GLUquadric* quad, GLenum which, _GLUfuncptr fn) {
  if (!quad) return;
  if (which != GLU_ERROR) return quad->error(GLU_INVALID_ENUM);
  // The callback is passed type-erased; GLU_ERROR's real type takes the error code.
  quad->errorCallback = reinterpret_cast<void(GLAPIENTRY*)(GLenum)>(fn);
}

GLAPI void GLAPIENTRY gluQuadricDrawStyle(GLUquadric* quad, GLenum draw) {
  if (!quad) return;
  if (!oneOf(draw, {GLU_POINT, GLU_LINE, GLU_FILL, GLU_SILHOUETTE}))
    return quad->error(GLU_INVALID_ENUM);
  quad->style.drawStyle = draw;
}

GLAPI void GLAPIENTRY gluQuadricNormals(GLUquadric* quad, GLenum normal) {
  if (!quad) return;
  if (!oneOf(normal, {GLU_NONE, GLU_FLAT, GLU_SMOOTH})) return quad->error(GLU_INVALID_ENUM);
  quad->style.normals = normal;
}

GLAPI void GLAPIENTRY gluQuadricOrientation(GLUquadric* quad, GLenum orientation) {
  if (!quad) return;
  if (!oneOf(orientation, {GLU_OUTSIDE, GLU_INSIDE})) return quad->error(GLU_INVALID_ENUM);
  quad->style.orientation = orientation;
}

GLAPI void GLAPIENTRY gluQuadricTexture(GLUquadric* quad, GLboolean texture) {
  if (quad) quad->style.texture = texture != GL_FALSE;
}

GLAPI void GLAPIENTRY gluSphere(GLUquadric* quad, GLdouble radius, GLint slices, GLint stacks) {
  if (!quad) return;
  softgl::glu::GlEmitter gl;
  quad->report(softgl::glu::emitSphere(quad->style, gl, radius, slices, stacks));
}

GLAPI void GLAPIENTRY gluCylinder(GLUquadric* quad, GLdouble base, GLdouble top, GLdouble height,
                                  GLint slices, GLint stacks) {
  if (!quad) return;
  softgl::glu::GlEmitter gl;
  quad->report(softgl::glu::emitCylinder(quad->style, gl, base, top, height, slices, stacks));
}

GLAPI void GLAPIENTRY gluDisk(GLUquadric* quad, GLdouble inner, GLdouble outer, GLint slices,
                              GLint loops) {
  gluPartialDisk(quad, inner, outer, slices, loops, 0.0, 360.0);
}

GLAPI void GLAPIENTRY gluPartialDisk(GLUquadric* quad, GLdouble inner, GLdouble outer, GLint slices,
                                     GLint loops, GLdouble start, GLdouble sweep) {
  if (!quad) return;
  softgl::glu::GlEmitter gl;
  quad->report(
      softgl::glu::emitPartialDisk(quad->style, gl, inner, outer, slices, loops, start, sweep));
}

}  // extern "C"
