// Transformation entry points (GL 1.5 §2.11-2.12): matrices, viewport,
// depth range, clip planes.
#include <algorithm>

#include "api/dispatch.hpp"
#include "state/transform/clip_planes.hpp"
#include "state/transform/matrices.hpp"
#include "state/transform/viewport.hpp"

using namespace softgl;

namespace {

template <typename T>
state::Matrix16 copyMatrix(const T* m) {
  state::Matrix16 out{};
  std::copy(m, m + 16, out.begin());
  return out;
}

// The matrix commands read 16 values; a null pointer (undefined in GL) is
// ignored rather than read, so it never crashes.
template <auto Op, typename T>
void matrixCommand(const T* m) {
  if (m) api::listed<Op>(copyMatrix(m));
}

}  // namespace

extern "C" {

GLAPI void GLAPIENTRY glMatrixMode(GLenum mode) {
  api::listed<state::matrixMode>(mode);
}
GLAPI void GLAPIENTRY glActiveTexture(GLenum texture) {
  api::listed<state::activeTexture>(texture);
}
GLAPI void GLAPIENTRY glLoadIdentity(void) {
  api::listed<state::loadIdentity>();
}
GLAPI void GLAPIENTRY glLoadMatrixf(const GLfloat* m) {
  matrixCommand<state::loadMatrix>(m);
}
GLAPI void GLAPIENTRY glLoadMatrixd(const GLdouble* m) {
  matrixCommand<state::loadMatrix>(m);
}
GLAPI void GLAPIENTRY glMultMatrixf(const GLfloat* m) {
  matrixCommand<state::multMatrix>(m);
}
GLAPI void GLAPIENTRY glMultMatrixd(const GLdouble* m) {
  matrixCommand<state::multMatrix>(m);
}
GLAPI void GLAPIENTRY glLoadTransposeMatrixf(const GLfloat* m) {
  matrixCommand<state::loadTransposeMatrix>(m);
}
GLAPI void GLAPIENTRY glLoadTransposeMatrixd(const GLdouble* m) {
  matrixCommand<state::loadTransposeMatrix>(m);
}
GLAPI void GLAPIENTRY glMultTransposeMatrixf(const GLfloat* m) {
  matrixCommand<state::multTransposeMatrix>(m);
}
GLAPI void GLAPIENTRY glMultTransposeMatrixd(const GLdouble* m) {
  matrixCommand<state::multTransposeMatrix>(m);
}
// ARB_transpose_matrix names of the four above.
GLAPI void GLAPIENTRY glLoadTransposeMatrixfARB(const GLfloat* m) {
  matrixCommand<state::loadTransposeMatrix>(m);
}
GLAPI void GLAPIENTRY glLoadTransposeMatrixdARB(const GLdouble* m) {
  matrixCommand<state::loadTransposeMatrix>(m);
}
GLAPI void GLAPIENTRY glMultTransposeMatrixfARB(const GLfloat* m) {
  matrixCommand<state::multTransposeMatrix>(m);
}
GLAPI void GLAPIENTRY glMultTransposeMatrixdARB(const GLdouble* m) {
  matrixCommand<state::multTransposeMatrix>(m);
}
GLAPI void GLAPIENTRY glPushMatrix(void) {
  api::listed<state::pushMatrix>();
}
GLAPI void GLAPIENTRY glPopMatrix(void) {
  api::listed<state::popMatrix>();
}

GLAPI void GLAPIENTRY glTranslated(GLdouble x, GLdouble y, GLdouble z) {
  api::listed<state::translate>(x, y, z);
}
GLAPI void GLAPIENTRY glTranslatef(GLfloat x, GLfloat y, GLfloat z) {
  api::listed<state::translate>(double{x}, double{y}, double{z});
}
GLAPI void GLAPIENTRY glRotated(GLdouble a, GLdouble x, GLdouble y, GLdouble z) {
  api::listed<state::rotate>(a, x, y, z);
}
GLAPI void GLAPIENTRY glRotatef(GLfloat a, GLfloat x, GLfloat y, GLfloat z) {
  api::listed<state::rotate>(double{a}, double{x}, double{y}, double{z});
}
GLAPI void GLAPIENTRY glScaled(GLdouble x, GLdouble y, GLdouble z) {
  api::listed<state::scale>(x, y, z);
}
GLAPI void GLAPIENTRY glScalef(GLfloat x, GLfloat y, GLfloat z) {
  api::listed<state::scale>(double{x}, double{y}, double{z});
}
GLAPI void GLAPIENTRY glFrustum(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n,
                                GLdouble f) {
  api::listed<state::frustum>(l, r, b, t, n, f);
}
GLAPI void GLAPIENTRY glOrtho(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n,
                              GLdouble f) {
  api::listed<state::ortho>(l, r, b, t, n, f);
}

GLAPI void GLAPIENTRY glViewport(GLint x, GLint y, GLsizei width, GLsizei height) {
  api::listed<state::viewport>(x, y, width, height);
}
GLAPI void GLAPIENTRY glDepthRange(GLdouble zNear, GLdouble zFar) {
  api::listed<state::depthRange>(zNear, zFar);
}

GLAPI void GLAPIENTRY glClipPlane(GLenum plane, const GLdouble* equation) {
  api::listed<state::clipPlane>(
      plane, std::array<double, 4>{equation[0], equation[1], equation[2], equation[3]});
}

}  // extern "C"
