#pragma once
// The matrices and projections of GLU 1.3 §4, as pure functions of their
// arguments so that the GL entry points and the tests share one computation.
// Matrices are column-major, as glLoadMatrixd and glGetDoublev expect.
#include <optional>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace softgl::glu {

using Mat4 = glm::dmat4;

// Rectangle (x, y, width, height) of a viewport, as glGetIntegerv(GL_VIEWPORT) returns it.
struct Viewport {
  double x, y, width, height;
};

// gluPerspective; no matrix when fovy is a multiple of 180, aspect is 0 or zNear == zFar.
std::optional<Mat4> perspective(double fovyDegrees, double aspect, double zNear, double zFar);

// gluLookAt as the classic libGLU issues it: a single-precision rotation
// (glMultMatrixf) followed by the translation of the eye to the origin
// (glTranslated). Issuing the same two commands keeps images bit-identical.
struct LookAtCommands {
  glm::mat4 rotation;
  glm::dvec3 translation;
};
LookAtCommands lookAtCommands(glm::dvec3 eye, glm::dvec3 center, glm::dvec3 up);
// The product of those commands.
Mat4 lookAt(glm::dvec3 eye, glm::dvec3 center, glm::dvec3 up);

// gluOrtho2D: glOrtho with near -1 and far 1.
Mat4 ortho2D(double left, double right, double bottom, double top);

// gluPickMatrix as glTranslatef then glScalef (as the classic libGLU issues
// it); none when the pick region is empty.
struct PickCommands {
  glm::vec3 translation;
  glm::vec3 scale;
};
std::optional<PickCommands> pickCommands(double x, double y, double width, double height,
                                         const Viewport& viewport);
// The product of those commands.
std::optional<Mat4> pickMatrix(double x, double y, double width, double height,
                               const Viewport& viewport);

// gluProject: object to window coordinates; none when the clip w is 0.
std::optional<glm::dvec3> project(glm::dvec3 object, const Mat4& model, const Mat4& proj,
                                  const Viewport& viewport);

// gluUnProject4: window (with clip w and depth range) to object coordinates;
// none when proj * model is singular or the result has w == 0.
std::optional<glm::dvec4> unproject4(glm::dvec4 window, const Mat4& model, const Mat4& proj,
                                     const Viewport& viewport, double nearVal, double farVal);

// The inverse of m, or none when m is singular.
std::optional<Mat4> invert(const Mat4& m);

}  // namespace softgl::glu
