// Evaluators (GL 1.5 §5.1). All are compiled into display lists; glMap*
// copies its control points first, as a list must hold their values.
#include "api/dispatch.hpp"
#include "state/lists/evaluators.hpp"

using namespace softgl;

namespace {

template <typename T>
void map1(GLenum target, T u1, T u2, GLint stride, GLint order, const T* points) {
  api::listed<state::map1>(target, float(u1), float(u2), stride, order,
                           state::copyMap1Points(target, stride, order, points));
}

template <typename T>
void map2(GLenum target, T u1, T u2, GLint ustride, GLint uorder, T v1, T v2, GLint vstride,
          GLint vorder, const T* points) {
  api::listed<state::map2>(target, float(u1), float(u2), ustride, uorder, float(v1), float(v2),
                           vstride, vorder,
                           state::copyMap2Points(target, ustride, uorder, vstride, vorder, points));
}

template <typename T, typename Convert>
void getMap(GLenum target, GLenum query, T* v, Convert convert) {
  const std::vector<double> values = api::immediate<state::getMap>(target, query);
  if (!v) return;
  for (std::size_t i = 0; i < values.size(); ++i) v[i] = convert(values[i]);
}

}  // namespace

extern "C" {

GLAPI void GLAPIENTRY glMap1f(GLenum target, GLfloat u1, GLfloat u2, GLint stride, GLint order,
                              const GLfloat* points) {
  map1(target, u1, u2, stride, order, points);
}
GLAPI void GLAPIENTRY glMap1d(GLenum target, GLdouble u1, GLdouble u2, GLint stride, GLint order,
                              const GLdouble* points) {
  map1(target, u1, u2, stride, order, points);
}
GLAPI void GLAPIENTRY glMap2f(GLenum target, GLfloat u1, GLfloat u2, GLint ustride, GLint uorder,
                              GLfloat v1, GLfloat v2, GLint vstride, GLint vorder,
                              const GLfloat* points) {
  map2(target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, points);
}
GLAPI void GLAPIENTRY glMap2d(GLenum target, GLdouble u1, GLdouble u2, GLint ustride, GLint uorder,
                              GLdouble v1, GLdouble v2, GLint vstride, GLint vorder,
                              const GLdouble* points) {
  map2(target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, points);
}
GLAPI void GLAPIENTRY glMapGrid1f(GLint un, GLfloat u1, GLfloat u2) {
  api::listed<state::mapGrid1>(un, u1, u2);
}
GLAPI void GLAPIENTRY glMapGrid1d(GLint un, GLdouble u1, GLdouble u2) {
  api::listed<state::mapGrid1>(un, float(u1), float(u2));
}
GLAPI void GLAPIENTRY glMapGrid2f(GLint un, GLfloat u1, GLfloat u2, GLint vn, GLfloat v1,
                                  GLfloat v2) {
  api::listed<state::mapGrid2>(un, u1, u2, vn, v1, v2);
}
GLAPI void GLAPIENTRY glMapGrid2d(GLint un, GLdouble u1, GLdouble u2, GLint vn, GLdouble v1,
                                  GLdouble v2) {
  api::listed<state::mapGrid2>(un, float(u1), float(u2), vn, float(v1), float(v2));
}
GLAPI void GLAPIENTRY glEvalCoord1f(GLfloat u) {
  api::listed<state::evalCoord1>(double(u));
}
GLAPI void GLAPIENTRY glEvalCoord1d(GLdouble u) {
  api::listed<state::evalCoord1>(u);
}
GLAPI void GLAPIENTRY glEvalCoord1fv(const GLfloat* u) {
  if (u) glEvalCoord1f(u[0]);
}
GLAPI void GLAPIENTRY glEvalCoord1dv(const GLdouble* u) {
  if (u) glEvalCoord1d(u[0]);
}
GLAPI void GLAPIENTRY glEvalCoord2f(GLfloat u, GLfloat v) {
  api::listed<state::evalCoord2>(double(u), double(v));
}
GLAPI void GLAPIENTRY glEvalCoord2d(GLdouble u, GLdouble v) {
  api::listed<state::evalCoord2>(u, v);
}
GLAPI void GLAPIENTRY glEvalCoord2fv(const GLfloat* u) {
  if (u) glEvalCoord2f(u[0], u[1]);
}
GLAPI void GLAPIENTRY glEvalCoord2dv(const GLdouble* u) {
  if (u) glEvalCoord2d(u[0], u[1]);
}
GLAPI void GLAPIENTRY glEvalPoint1(GLint i) {
  api::listed<state::evalPoint1>(i);
}
GLAPI void GLAPIENTRY glEvalPoint2(GLint i, GLint j) {
  api::listed<state::evalPoint2>(i, j);
}
GLAPI void GLAPIENTRY glEvalMesh1(GLenum mode, GLint i1, GLint i2) {
  api::listed<state::evalMesh1>(mode, i1, i2);
}
GLAPI void GLAPIENTRY glEvalMesh2(GLenum mode, GLint i1, GLint i2, GLint j1, GLint j2) {
  api::listed<state::evalMesh2>(mode, i1, i2, j1, j2);
}
GLAPI void GLAPIENTRY glGetMapdv(GLenum target, GLenum query, GLdouble* v) {
  getMap(target, query, v, [](double x) { return x; });
}
GLAPI void GLAPIENTRY glGetMapfv(GLenum target, GLenum query, GLfloat* v) {
  getMap(target, query, v, [](double x) { return float(x); });
}
GLAPI void GLAPIENTRY glGetMapiv(GLenum target, GLenum query, GLint* v) {
  getMap(target, query, v, [](double x) { return GLint(std::lround(x)); });
}

}  // extern "C"
