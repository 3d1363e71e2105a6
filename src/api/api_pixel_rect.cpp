// Raster position and pixel rectangle entry points (GL 1.5 §2.13, §3.6-3.7,
// §4.3.3; glWindowPos is GL 1.4). glDrawPixels and glBitmap copy their image
// when compiled into a display list.
#include "api/dispatch.hpp"
#include "state/pixels/rectangles.hpp"
#include "state/pixels/raster_pos.hpp"

using namespace softgl;

namespace {

template <typename T>
float f(T v) {
  return static_cast<float>(v);
}

}  // namespace

extern "C" {

GLAPI void APIENTRY glRasterPos2s(GLshort x, GLshort y) {
  api::listed<state::rasterPos>(f(x), f(y), 0.0f, 1.0f);
}
GLAPI void APIENTRY glRasterPos2sv(const GLshort* v) {
  api::listed<state::rasterPos>(f(v[0]), f(v[1]), 0.0f, 1.0f);
}
GLAPI void APIENTRY glRasterPos2i(GLint x, GLint y) {
  api::listed<state::rasterPos>(f(x), f(y), 0.0f, 1.0f);
}
GLAPI void APIENTRY glRasterPos2iv(const GLint* v) {
  api::listed<state::rasterPos>(f(v[0]), f(v[1]), 0.0f, 1.0f);
}
GLAPI void APIENTRY glRasterPos2f(GLfloat x, GLfloat y) {
  api::listed<state::rasterPos>(f(x), f(y), 0.0f, 1.0f);
}
GLAPI void APIENTRY glRasterPos2fv(const GLfloat* v) {
  api::listed<state::rasterPos>(f(v[0]), f(v[1]), 0.0f, 1.0f);
}
GLAPI void APIENTRY glRasterPos2d(GLdouble x, GLdouble y) {
  api::listed<state::rasterPos>(f(x), f(y), 0.0f, 1.0f);
}
GLAPI void APIENTRY glRasterPos2dv(const GLdouble* v) {
  api::listed<state::rasterPos>(f(v[0]), f(v[1]), 0.0f, 1.0f);
}
GLAPI void APIENTRY glRasterPos3s(GLshort x, GLshort y, GLshort z) {
  api::listed<state::rasterPos>(f(x), f(y), f(z), 1.0f);
}
GLAPI void APIENTRY glRasterPos3sv(const GLshort* v) {
  api::listed<state::rasterPos>(f(v[0]), f(v[1]), f(v[2]), 1.0f);
}
GLAPI void APIENTRY glRasterPos3i(GLint x, GLint y, GLint z) {
  api::listed<state::rasterPos>(f(x), f(y), f(z), 1.0f);
}
GLAPI void APIENTRY glRasterPos3iv(const GLint* v) {
  api::listed<state::rasterPos>(f(v[0]), f(v[1]), f(v[2]), 1.0f);
}
GLAPI void APIENTRY glRasterPos3f(GLfloat x, GLfloat y, GLfloat z) {
  api::listed<state::rasterPos>(f(x), f(y), f(z), 1.0f);
}
GLAPI void APIENTRY glRasterPos3fv(const GLfloat* v) {
  api::listed<state::rasterPos>(f(v[0]), f(v[1]), f(v[2]), 1.0f);
}
GLAPI void APIENTRY glRasterPos3d(GLdouble x, GLdouble y, GLdouble z) {
  api::listed<state::rasterPos>(f(x), f(y), f(z), 1.0f);
}
GLAPI void APIENTRY glRasterPos3dv(const GLdouble* v) {
  api::listed<state::rasterPos>(f(v[0]), f(v[1]), f(v[2]), 1.0f);
}
GLAPI void APIENTRY glRasterPos4s(GLshort x, GLshort y, GLshort z, GLshort w) {
  api::listed<state::rasterPos>(f(x), f(y), f(z), f(w));
}
GLAPI void APIENTRY glRasterPos4sv(const GLshort* v) {
  api::listed<state::rasterPos>(f(v[0]), f(v[1]), f(v[2]), f(v[3]));
}
GLAPI void APIENTRY glRasterPos4i(GLint x, GLint y, GLint z, GLint w) {
  api::listed<state::rasterPos>(f(x), f(y), f(z), f(w));
}
GLAPI void APIENTRY glRasterPos4iv(const GLint* v) {
  api::listed<state::rasterPos>(f(v[0]), f(v[1]), f(v[2]), f(v[3]));
}
GLAPI void APIENTRY glRasterPos4f(GLfloat x, GLfloat y, GLfloat z, GLfloat w) {
  api::listed<state::rasterPos>(f(x), f(y), f(z), f(w));
}
GLAPI void APIENTRY glRasterPos4fv(const GLfloat* v) {
  api::listed<state::rasterPos>(f(v[0]), f(v[1]), f(v[2]), f(v[3]));
}
GLAPI void APIENTRY glRasterPos4d(GLdouble x, GLdouble y, GLdouble z, GLdouble w) {
  api::listed<state::rasterPos>(f(x), f(y), f(z), f(w));
}
GLAPI void APIENTRY glRasterPos4dv(const GLdouble* v) {
  api::listed<state::rasterPos>(f(v[0]), f(v[1]), f(v[2]), f(v[3]));
}
GLAPI void APIENTRY glWindowPos2s(GLshort x, GLshort y) {
  api::listed<state::windowPos>(f(x), f(y), 0.0f);
}
GLAPI void APIENTRY glWindowPos2sv(const GLshort* v) {
  api::listed<state::windowPos>(f(v[0]), f(v[1]), 0.0f);
}
GLAPI void APIENTRY glWindowPos2i(GLint x, GLint y) {
  api::listed<state::windowPos>(f(x), f(y), 0.0f);
}
GLAPI void APIENTRY glWindowPos2iv(const GLint* v) {
  api::listed<state::windowPos>(f(v[0]), f(v[1]), 0.0f);
}
GLAPI void APIENTRY glWindowPos2f(GLfloat x, GLfloat y) {
  api::listed<state::windowPos>(f(x), f(y), 0.0f);
}
GLAPI void APIENTRY glWindowPos2fv(const GLfloat* v) {
  api::listed<state::windowPos>(f(v[0]), f(v[1]), 0.0f);
}
GLAPI void APIENTRY glWindowPos2d(GLdouble x, GLdouble y) {
  api::listed<state::windowPos>(f(x), f(y), 0.0f);
}
GLAPI void APIENTRY glWindowPos2dv(const GLdouble* v) {
  api::listed<state::windowPos>(f(v[0]), f(v[1]), 0.0f);
}
GLAPI void APIENTRY glWindowPos3s(GLshort x, GLshort y, GLshort z) {
  api::listed<state::windowPos>(f(x), f(y), f(z));
}
GLAPI void APIENTRY glWindowPos3sv(const GLshort* v) {
  api::listed<state::windowPos>(f(v[0]), f(v[1]), f(v[2]));
}
GLAPI void APIENTRY glWindowPos3i(GLint x, GLint y, GLint z) {
  api::listed<state::windowPos>(f(x), f(y), f(z));
}
GLAPI void APIENTRY glWindowPos3iv(const GLint* v) {
  api::listed<state::windowPos>(f(v[0]), f(v[1]), f(v[2]));
}
GLAPI void APIENTRY glWindowPos3f(GLfloat x, GLfloat y, GLfloat z) {
  api::listed<state::windowPos>(f(x), f(y), f(z));
}
GLAPI void APIENTRY glWindowPos3fv(const GLfloat* v) {
  api::listed<state::windowPos>(f(v[0]), f(v[1]), f(v[2]));
}
GLAPI void APIENTRY glWindowPos3d(GLdouble x, GLdouble y, GLdouble z) {
  api::listed<state::windowPos>(f(x), f(y), f(z));
}
GLAPI void APIENTRY glWindowPos3dv(const GLdouble* v) {
  api::listed<state::windowPos>(f(v[0]), f(v[1]), f(v[2]));
}
GLAPI void APIENTRY glDrawPixels(GLsizei width, GLsizei height, GLenum format, GLenum type,
                                 const void* pixels) {
  api::listed<state::drawPixels>(width, height, format, type,
                                 state::pixelImage(width, height, format, type, pixels));
}
GLAPI void APIENTRY glCopyPixels(GLint x, GLint y, GLsizei width, GLsizei height, GLenum type) {
  api::listed<state::copyPixels>(x, y, width, height, type);
}
GLAPI void APIENTRY glBitmap(GLsizei width, GLsizei height, GLfloat xorig, GLfloat yorig,
                             GLfloat xmove, GLfloat ymove, const GLubyte* bitmap) {
  api::listed<state::bitmap>(width, height, xorig, yorig, xmove, ymove,
                             state::pixelImage(width, height, GL_COLOR_INDEX, GL_BITMAP, bitmap));
}

}  // extern "C"
