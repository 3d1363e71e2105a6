#include "glu/matrix.hpp"

#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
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

LookAtCommands lookAtCommands(glm::dvec3 eye, glm::dvec3 center, glm::dvec3 up) {
  // Normalizing a zero vector leaves it zero rather than producing NaN; the
  // result is then a degenerate but finite matrix.
  auto normalized = [](glm::vec3 v) {
    const auto len = static_cast<float>(std::sqrt(static_cast<double>(glm::dot(v, v))));
    return len == 0.0f ? v : v / len;
  };
  const glm::vec3 forward = normalized(glm::vec3(center - eye));
  const glm::vec3 side = normalized(glm::cross(forward, glm::vec3(up)));
  const glm::vec3 trueUp = glm::cross(side, forward);
  glm::mat4 rotation(1.0f);
  for (int c = 0; c < 3; ++c) {
    rotation[c][0] = side[c];
    rotation[c][1] = trueUp[c];
    rotation[c][2] = -forward[c];
  }
  return {rotation, -eye};
}

Mat4 lookAt(glm::dvec3 eye, glm::dvec3 center, glm::dvec3 up) {
  const LookAtCommands c = lookAtCommands(eye, center, up);
  return Mat4(c.rotation) * glm::translate(Mat4(1.0), c.translation);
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

std::optional<PickCommands> pickCommands(double x, double y, double width, double height,
                                         const Viewport& viewport) {
  if (width <= 0.0 || height <= 0.0) return std::nullopt;
  // Move the pick region's centre to the origin, then scale it to fill clip space.
  return PickCommands{
      {static_cast<float>((viewport.width - 2.0 * (x - viewport.x)) / width),
       static_cast<float>((viewport.height - 2.0 * (y - viewport.y)) / height), 0.0f},
      {static_cast<float>(viewport.width / width), static_cast<float>(viewport.height / height),
       1.0f}};
}

std::optional<Mat4> pickMatrix(double x, double y, double width, double height,
                               const Viewport& viewport) {
  const auto c = pickCommands(x, y, width, height, viewport);
  if (!c) return std::nullopt;
  return glm::scale(glm::translate(Mat4(1.0), glm::dvec3(c->translation)), glm::dvec3(c->scale));
}

std::optional<glm::dvec3> project(glm::dvec3 object, const Mat4& model, const Mat4& proj,
                                  const Viewport& viewport) {
  const glm::dvec4 clip = proj * (model * glm::dvec4(object, 1.0));
  if (clip.w == 0.0) return std::nullopt;
  // Evaluated in the classic libGLU's order, so results round the same way.
  const glm::dvec3 unit = glm::dvec3(clip) / clip.w * 0.5 + 0.5;
  return glm::dvec3(unit.x * viewport.width + viewport.x, unit.y * viewport.height + viewport.y,
                    unit.z);
}

std::optional<glm::dvec4> unproject4(glm::dvec4 window, const Mat4& model, const Mat4& proj,
                                     const Viewport& viewport, double nearVal, double farVal) {
  const std::optional<Mat4> inverse = invert(proj * model);
  if (!inverse) return std::nullopt;
  const glm::dvec3 unit((window.x - viewport.x) / viewport.width,
                        (window.y - viewport.y) / viewport.height,
                        (window.z - nearVal) / (farVal - nearVal));
  const glm::dvec4 ndc(unit * 2.0 - 1.0, window.w);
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
