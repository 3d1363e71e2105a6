#include "glu/matrix.hpp"

#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

namespace softgl::glu {

std::optional<Mat4> perspective(double fovyDegrees, double aspect, double zNear, double zFar) {
  const double halfAngle = fovyDegrees / 2.0 * std::numbers::pi / 180.0;
  const double sine = std::sin(halfAngle);
  const double depth = zFar - zNear;
  if (depth == 0.0 || sine == 0.0 || aspect == 0.0) return std::nullopt;
  const double f = std::cos(halfAngle) / sine;  // cot(fovy / 2)
  Mat4 m(0.0);
  m[0][0] = f / aspect;
  m[1][1] = f;
  m[2][2] = -(zFar + zNear) / depth;
  m[2][3] = -1.0;
  m[3][2] = -2.0 * zNear * zFar / depth;
  return m;
}

Mat4 lookAt(glm::dvec3 eye, glm::dvec3 center, glm::dvec3 up) {
  // Normalizing a zero vector leaves it zero (as the classic GLU does) rather
  // than producing NaN; the result is then a degenerate but finite matrix.
  auto normalized = [](glm::dvec3 v) {
    const double len = glm::length(v);
    return len == 0.0 ? v : v / len;
  };
  const glm::dvec3 forward = normalized(center - eye);
  const glm::dvec3 side = normalized(glm::cross(forward, up));
  const glm::dvec3 trueUp = glm::cross(side, forward);
  Mat4 m(1.0);
  for (int c = 0; c < 3; ++c) {
    m[c][0] = side[c];
    m[c][1] = trueUp[c];
    m[c][2] = -forward[c];
  }
  m[3][0] = -glm::dot(side, eye);
  m[3][1] = -glm::dot(trueUp, eye);
  m[3][2] = glm::dot(forward, eye);
  return m;
}

Mat4 ortho2D(double left, double right, double bottom, double top) {
  Mat4 m(1.0);
  m[0][0] = 2.0 / (right - left);
  m[1][1] = 2.0 / (top - bottom);
  m[2][2] = -1.0;
  m[3][0] = -(right + left) / (right - left);
  m[3][1] = -(top + bottom) / (top - bottom);
  return m;
}

std::optional<Mat4> pickMatrix(double x, double y, double width, double height,
                               const Viewport& viewport) {
  if (width <= 0.0 || height <= 0.0) return std::nullopt;
  // Scale the pick region to fill clip space and move its centre to the origin.
  Mat4 m(1.0);
  m[0][0] = viewport.width / width;
  m[1][1] = viewport.height / height;
  m[3][0] = (viewport.width - 2.0 * (x - viewport.x)) / width;
  m[3][1] = (viewport.height - 2.0 * (y - viewport.y)) / height;
  return m;
}

std::optional<glm::dvec3> project(glm::dvec3 object, const Mat4& model, const Mat4& proj,
                                  const Viewport& viewport) {
  const glm::dvec4 clip = proj * (model * glm::dvec4(object, 1.0));
  if (clip.w == 0.0) return std::nullopt;
  const glm::dvec3 ndc = glm::dvec3(clip) / clip.w;
  return glm::dvec3(viewport.x + (1.0 + ndc.x) * viewport.width / 2.0,
                    viewport.y + (1.0 + ndc.y) * viewport.height / 2.0, (1.0 + ndc.z) / 2.0);
}

std::optional<glm::dvec4> unproject4(glm::dvec4 window, const Mat4& model, const Mat4& proj,
                                     const Viewport& viewport, double nearVal, double farVal) {
  const std::optional<Mat4> inverse = invert(proj * model);
  if (!inverse) return std::nullopt;
  const glm::dvec4 ndc(2.0 * (window.x - viewport.x) / viewport.width - 1.0,
                       2.0 * (window.y - viewport.y) / viewport.height - 1.0,
                       2.0 * (window.z - nearVal) / (farVal - nearVal) - 1.0, window.w);
  const glm::dvec4 object = *inverse * ndc;
  if (object.w == 0.0) return std::nullopt;
  return object;
}

std::optional<Mat4> invert(const Mat4& m) {
  const double det = glm::determinant(m);
  if (det == 0.0 || !std::isfinite(det)) return std::nullopt;
  return glm::inverse(m);
}

}  // namespace softgl::glu
