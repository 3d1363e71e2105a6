// The matrix entry points of GLU 1.3 §4: each multiplies the current GL
// matrix by one matrix from glu/matrix.hpp (or returns the projection).
#include <GL/glu.h>

#include <glm/gtc/type_ptr.hpp>

#include "glu/matrix.hpp"

namespace {

using softgl::glu::Mat4;
using softgl::glu::Viewport;

Viewport toViewport(const GLint* view) {
  return {static_cast<double>(view[0]), static_cast<double>(view[1]), static_cast<double>(view[2]),
          static_cast<double>(view[3])};
}

Mat4 toMat4(const GLdouble* m) {
  return glm::make_mat4(m);
}

void multiply(const Mat4& m) {
  glMultMatrixd(glm::value_ptr(m));
}

}  // namespace

extern "C" {

GLAPI void GLAPIENTRY gluOrtho2D(GLdouble left, GLdouble right, GLdouble bottom, GLdouble top) {
  glOrtho(left, right, bottom, top, -1.0, 1.0);
}

GLAPI void GLAPIENTRY gluPerspective(GLdouble fovy, GLdouble aspect, GLdouble zNear,
                                     GLdouble zFar) {
  if (const auto m = softgl::glu::perspective(fovy, aspect, zNear, zFar)) multiply(*m);
}

GLAPI void GLAPIENTRY gluLookAt(GLdouble eyeX, GLdouble eyeY, GLdouble eyeZ, GLdouble centerX,
                                GLdouble centerY, GLdouble centerZ, GLdouble upX, GLdouble upY,
                                GLdouble upZ) {
  const auto c =
      softgl::glu::lookAtCommands({eyeX, eyeY, eyeZ}, {centerX, centerY, centerZ}, {upX, upY, upZ});
  glMultMatrixf(glm::value_ptr(c.rotation));
  glTranslated(c.translation.x, c.translation.y, c.translation.z);
}

GLAPI void GLAPIENTRY gluPickMatrix(GLdouble x, GLdouble y, GLdouble delX, GLdouble delY,
                                    GLint* viewport) {
  if (!viewport) return;
  if (const auto c = softgl::glu::pickCommands(x, y, delX, delY, toViewport(viewport))) {
    glTranslatef(c->translation.x, c->translation.y, c->translation.z);
    glScalef(c->scale.x, c->scale.y, c->scale.z);
  }
}

GLAPI GLint GLAPIENTRY gluProject(GLdouble objX, GLdouble objY, GLdouble objZ,
                                  const GLdouble* model, const GLdouble* proj, const GLint* view,
                                  GLdouble* winX, GLdouble* winY, GLdouble* winZ) {
  const auto win =
      softgl::glu::project({objX, objY, objZ}, toMat4(model), toMat4(proj), toViewport(view));
  if (!win) return GL_FALSE;
  *winX = win->x;
  *winY = win->y;
  *winZ = win->z;
  return GL_TRUE;
}

GLAPI GLint GLAPIENTRY gluUnProject4(GLdouble winX, GLdouble winY, GLdouble winZ, GLdouble clipW,
                                     const GLdouble* model, const GLdouble* proj, const GLint* view,
                                     GLdouble nearVal, GLdouble farVal, GLdouble* objX,
                                     GLdouble* objY, GLdouble* objZ, GLdouble* objW) {
  const auto obj = softgl::glu::unproject4({winX, winY, winZ, clipW}, toMat4(model), toMat4(proj),
                                           toViewport(view), nearVal, farVal);
  if (!obj) return GL_FALSE;
  *objX = obj->x;
  *objY = obj->y;
  *objZ = obj->z;
  *objW = obj->w;
  return GL_TRUE;
}

GLAPI GLint GLAPIENTRY gluUnProject(GLdouble winX, GLdouble winY, GLdouble winZ,
                                    const GLdouble* model, const GLdouble* proj, const GLint* view,
                                    GLdouble* objX, GLdouble* objY, GLdouble* objZ) {
  // gluUnProject is gluUnProject4 with w = 1 and depth range [0, 1], divided by w.
  const auto obj = softgl::glu::unproject4({winX, winY, winZ, 1.0}, toMat4(model), toMat4(proj),
                                           toViewport(view), 0.0, 1.0);
  if (!obj) return GL_FALSE;
  *objX = obj->x / obj->w;
  *objY = obj->y / obj->w;
  *objZ = obj->z / obj->w;
  return GL_TRUE;
}

}  // extern "C"
