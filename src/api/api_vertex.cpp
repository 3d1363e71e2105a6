// Vertex input entry points (GL 1.5 §2.6-2.10): glBegin/glEnd and the
// current attributes, every component count and type.

#include "api/dispatch.hpp"
#include "state/core/int_conversion.hpp"
#include "state/vertex/immediate_input.hpp"

using namespace softgl;

namespace {

using state::normalizeComponent;  // colours and normals (table 2.6)

// Positions and texture coordinates convert directly (§2.7).
template <typename T>
float direct(T v) {
  return static_cast<float>(v);
}

template <typename T>
void vertex(T x, T y, T z, T w) {
  api::listed<state::vertex>(direct(x), direct(y), direct(z), direct(w));
}
template <typename T>
void color(T r, T g, T b, T a) {
  api::listed<state::color>(normalizeComponent(r), normalizeComponent(g), normalizeComponent(b),
                            normalizeComponent(a));
}
template <typename T>
void color3(T r, T g, T b) {
  api::listed<state::color>(normalizeComponent(r), normalizeComponent(g), normalizeComponent(b),
                            1.0f);
}
template <typename T>
void normal(T x, T y, T z) {
  api::listed<state::normal>(normalizeComponent(x), normalizeComponent(y), normalizeComponent(z));
}
template <typename T>
void texCoord(T s, T t, T r, T q) {
  api::listed<state::texCoord>(0, direct(s), direct(t), direct(r), direct(q));
}
template <typename T>
void multiTexCoord(GLenum target, T s, T t, T r, T q) {
  api::listed<state::multiTexCoord>(target, direct(s), direct(t), direct(r), direct(q));
}
template <typename T>
void rect(T x1, T y1, T x2, T y2) {
  api::listed<state::rect>(direct(x1), direct(y1), direct(x2), direct(y2));
}
template <typename T>
void setIndex(T c) {
  api::listed<state::index>(direct(c));
}

}  // namespace

extern "C" {

GLAPI void GLAPIENTRY glBegin(GLenum mode) {
  api::listed<state::begin>(mode);
}
GLAPI void GLAPIENTRY glEnd(void) {
  api::listed<state::end>();
}

// --- glVertex ------------------------------------------------------------
GLAPI void GLAPIENTRY glVertex2d(GLdouble x, GLdouble y) {
  vertex(x, y, 0.0, 1.0);
}
GLAPI void GLAPIENTRY glVertex2f(GLfloat x, GLfloat y) {
  vertex(x, y, 0.0f, 1.0f);
}
GLAPI void GLAPIENTRY glVertex2i(GLint x, GLint y) {
  vertex(x, y, 0, 1);
}
GLAPI void GLAPIENTRY glVertex2s(GLshort x, GLshort y) {
  vertex<GLshort>(x, y, 0, 1);
}
GLAPI void GLAPIENTRY glVertex3d(GLdouble x, GLdouble y, GLdouble z) {
  vertex(x, y, z, 1.0);
}
GLAPI void GLAPIENTRY glVertex3f(GLfloat x, GLfloat y, GLfloat z) {
  vertex(x, y, z, 1.0f);
}
GLAPI void GLAPIENTRY glVertex3i(GLint x, GLint y, GLint z) {
  vertex(x, y, z, 1);
}
GLAPI void GLAPIENTRY glVertex3s(GLshort x, GLshort y, GLshort z) {
  vertex<GLshort>(x, y, z, 1);
}
GLAPI void GLAPIENTRY glVertex4d(GLdouble x, GLdouble y, GLdouble z, GLdouble w) {
  vertex(x, y, z, w);
}
GLAPI void GLAPIENTRY glVertex4f(GLfloat x, GLfloat y, GLfloat z, GLfloat w) {
  vertex(x, y, z, w);
}
GLAPI void GLAPIENTRY glVertex4i(GLint x, GLint y, GLint z, GLint w) {
  vertex(x, y, z, w);
}
GLAPI void GLAPIENTRY glVertex4s(GLshort x, GLshort y, GLshort z, GLshort w) {
  vertex(x, y, z, w);
}
GLAPI void GLAPIENTRY glVertex2dv(const GLdouble* v) {
  vertex(v[0], v[1], 0.0, 1.0);
}
GLAPI void GLAPIENTRY glVertex2fv(const GLfloat* v) {
  vertex(v[0], v[1], 0.0f, 1.0f);
}
GLAPI void GLAPIENTRY glVertex2iv(const GLint* v) {
  vertex(v[0], v[1], 0, 1);
}
GLAPI void GLAPIENTRY glVertex2sv(const GLshort* v) {
  vertex<GLshort>(v[0], v[1], 0, 1);
}
GLAPI void GLAPIENTRY glVertex3dv(const GLdouble* v) {
  vertex(v[0], v[1], v[2], 1.0);
}
GLAPI void GLAPIENTRY glVertex3fv(const GLfloat* v) {
  vertex(v[0], v[1], v[2], 1.0f);
}
GLAPI void GLAPIENTRY glVertex3iv(const GLint* v) {
  vertex(v[0], v[1], v[2], 1);
}
GLAPI void GLAPIENTRY glVertex3sv(const GLshort* v) {
  vertex<GLshort>(v[0], v[1], v[2], 1);
}
GLAPI void GLAPIENTRY glVertex4dv(const GLdouble* v) {
  vertex(v[0], v[1], v[2], v[3]);
}
GLAPI void GLAPIENTRY glVertex4fv(const GLfloat* v) {
  vertex(v[0], v[1], v[2], v[3]);
}
GLAPI void GLAPIENTRY glVertex4iv(const GLint* v) {
  vertex(v[0], v[1], v[2], v[3]);
}
GLAPI void GLAPIENTRY glVertex4sv(const GLshort* v) {
  vertex(v[0], v[1], v[2], v[3]);
}

// --- glColor ------------------------------------------------------------------
GLAPI void GLAPIENTRY glColor3b(GLbyte r, GLbyte g, GLbyte b) {
  color3(r, g, b);
}
GLAPI void GLAPIENTRY glColor3d(GLdouble r, GLdouble g, GLdouble b) {
  color3(r, g, b);
}
GLAPI void GLAPIENTRY glColor3f(GLfloat r, GLfloat g, GLfloat b) {
  color3(r, g, b);
}
GLAPI void GLAPIENTRY glColor3i(GLint r, GLint g, GLint b) {
  color3(r, g, b);
}
GLAPI void GLAPIENTRY glColor3s(GLshort r, GLshort g, GLshort b) {
  color3(r, g, b);
}
GLAPI void GLAPIENTRY glColor3ub(GLubyte r, GLubyte g, GLubyte b) {
  color3(r, g, b);
}
GLAPI void GLAPIENTRY glColor3ui(GLuint r, GLuint g, GLuint b) {
  color3(r, g, b);
}
GLAPI void GLAPIENTRY glColor3us(GLushort r, GLushort g, GLushort b) {
  color3(r, g, b);
}
GLAPI void GLAPIENTRY glColor4b(GLbyte r, GLbyte g, GLbyte b, GLbyte a) {
  color(r, g, b, a);
}
GLAPI void GLAPIENTRY glColor4d(GLdouble r, GLdouble g, GLdouble b, GLdouble a) {
  color(r, g, b, a);
}
GLAPI void GLAPIENTRY glColor4f(GLfloat r, GLfloat g, GLfloat b, GLfloat a) {
  color(r, g, b, a);
}
GLAPI void GLAPIENTRY glColor4i(GLint r, GLint g, GLint b, GLint a) {
  color(r, g, b, a);
}
GLAPI void GLAPIENTRY glColor4s(GLshort r, GLshort g, GLshort b, GLshort a) {
  color(r, g, b, a);
}
GLAPI void GLAPIENTRY glColor4ub(GLubyte r, GLubyte g, GLubyte b, GLubyte a) {
  color(r, g, b, a);
}
GLAPI void GLAPIENTRY glColor4ui(GLuint r, GLuint g, GLuint b, GLuint a) {
  color(r, g, b, a);
}
GLAPI void GLAPIENTRY glColor4us(GLushort r, GLushort g, GLushort b, GLushort a) {
  color(r, g, b, a);
}
GLAPI void GLAPIENTRY glColor3bv(const GLbyte* v) {
  color3(v[0], v[1], v[2]);
}
GLAPI void GLAPIENTRY glColor3dv(const GLdouble* v) {
  color3(v[0], v[1], v[2]);
}
GLAPI void GLAPIENTRY glColor3fv(const GLfloat* v) {
  color3(v[0], v[1], v[2]);
}
GLAPI void GLAPIENTRY glColor3iv(const GLint* v) {
  color3(v[0], v[1], v[2]);
}
GLAPI void GLAPIENTRY glColor3sv(const GLshort* v) {
  color3(v[0], v[1], v[2]);
}
GLAPI void GLAPIENTRY glColor3ubv(const GLubyte* v) {
  color3(v[0], v[1], v[2]);
}
GLAPI void GLAPIENTRY glColor3uiv(const GLuint* v) {
  color3(v[0], v[1], v[2]);
}
GLAPI void GLAPIENTRY glColor3usv(const GLushort* v) {
  color3(v[0], v[1], v[2]);
}
GLAPI void GLAPIENTRY glColor4bv(const GLbyte* v) {
  color(v[0], v[1], v[2], v[3]);
}
GLAPI void GLAPIENTRY glColor4dv(const GLdouble* v) {
  color(v[0], v[1], v[2], v[3]);
}
GLAPI void GLAPIENTRY glColor4fv(const GLfloat* v) {
  color(v[0], v[1], v[2], v[3]);
}
GLAPI void GLAPIENTRY glColor4iv(const GLint* v) {
  color(v[0], v[1], v[2], v[3]);
}
GLAPI void GLAPIENTRY glColor4sv(const GLshort* v) {
  color(v[0], v[1], v[2], v[3]);
}
GLAPI void GLAPIENTRY glColor4ubv(const GLubyte* v) {
  color(v[0], v[1], v[2], v[3]);
}
GLAPI void GLAPIENTRY glColor4uiv(const GLuint* v) {
  color(v[0], v[1], v[2], v[3]);
}
GLAPI void GLAPIENTRY glColor4usv(const GLushort* v) {
  color(v[0], v[1], v[2], v[3]);
}

// --- glNormal -----------------------------------------------------------------
GLAPI void GLAPIENTRY glNormal3b(GLbyte x, GLbyte y, GLbyte z) {
  normal(x, y, z);
}
GLAPI void GLAPIENTRY glNormal3d(GLdouble x, GLdouble y, GLdouble z) {
  normal(x, y, z);
}
GLAPI void GLAPIENTRY glNormal3f(GLfloat x, GLfloat y, GLfloat z) {
  normal(x, y, z);
}
GLAPI void GLAPIENTRY glNormal3i(GLint x, GLint y, GLint z) {
  normal(x, y, z);
}
GLAPI void GLAPIENTRY glNormal3s(GLshort x, GLshort y, GLshort z) {
  normal(x, y, z);
}
GLAPI void GLAPIENTRY glNormal3bv(const GLbyte* v) {
  normal(v[0], v[1], v[2]);
}
GLAPI void GLAPIENTRY glNormal3dv(const GLdouble* v) {
  normal(v[0], v[1], v[2]);
}
GLAPI void GLAPIENTRY glNormal3fv(const GLfloat* v) {
  normal(v[0], v[1], v[2]);
}
GLAPI void GLAPIENTRY glNormal3iv(const GLint* v) {
  normal(v[0], v[1], v[2]);
}
GLAPI void GLAPIENTRY glNormal3sv(const GLshort* v) {
  normal(v[0], v[1], v[2]);
}

// --- glTexCoord (stored for the texture issue) -------------------------------------
GLAPI void GLAPIENTRY glTexCoord1d(GLdouble s) {
  texCoord(s, 0.0, 0.0, 1.0);
}
GLAPI void GLAPIENTRY glTexCoord1f(GLfloat s) {
  texCoord(s, 0.0f, 0.0f, 1.0f);
}
GLAPI void GLAPIENTRY glTexCoord1i(GLint s) {
  texCoord(s, 0, 0, 1);
}
GLAPI void GLAPIENTRY glTexCoord1s(GLshort s) {
  texCoord<GLshort>(s, 0, 0, 1);
}
GLAPI void GLAPIENTRY glTexCoord2d(GLdouble s, GLdouble t) {
  texCoord(s, t, 0.0, 1.0);
}
GLAPI void GLAPIENTRY glTexCoord2f(GLfloat s, GLfloat t) {
  texCoord(s, t, 0.0f, 1.0f);
}
GLAPI void GLAPIENTRY glTexCoord2i(GLint s, GLint t) {
  texCoord(s, t, 0, 1);
}
GLAPI void GLAPIENTRY glTexCoord2s(GLshort s, GLshort t) {
  texCoord<GLshort>(s, t, 0, 1);
}
GLAPI void GLAPIENTRY glTexCoord3d(GLdouble s, GLdouble t, GLdouble r) {
  texCoord(s, t, r, 1.0);
}
GLAPI void GLAPIENTRY glTexCoord3f(GLfloat s, GLfloat t, GLfloat r) {
  texCoord(s, t, r, 1.0f);
}
GLAPI void GLAPIENTRY glTexCoord3i(GLint s, GLint t, GLint r) {
  texCoord(s, t, r, 1);
}
GLAPI void GLAPIENTRY glTexCoord3s(GLshort s, GLshort t, GLshort r) {
  texCoord<GLshort>(s, t, r, 1);
}
GLAPI void GLAPIENTRY glTexCoord4d(GLdouble s, GLdouble t, GLdouble r, GLdouble q) {
  texCoord(s, t, r, q);
}
GLAPI void GLAPIENTRY glTexCoord4f(GLfloat s, GLfloat t, GLfloat r, GLfloat q) {
  texCoord(s, t, r, q);
}
GLAPI void GLAPIENTRY glTexCoord4i(GLint s, GLint t, GLint r, GLint q) {
  texCoord(s, t, r, q);
}
GLAPI void GLAPIENTRY glTexCoord4s(GLshort s, GLshort t, GLshort r, GLshort q) {
  texCoord(s, t, r, q);
}
GLAPI void GLAPIENTRY glTexCoord1dv(const GLdouble* v) {
  texCoord(v[0], 0.0, 0.0, 1.0);
}
GLAPI void GLAPIENTRY glTexCoord1fv(const GLfloat* v) {
  texCoord(v[0], 0.0f, 0.0f, 1.0f);
}
GLAPI void GLAPIENTRY glTexCoord1iv(const GLint* v) {
  texCoord(v[0], 0, 0, 1);
}
GLAPI void GLAPIENTRY glTexCoord1sv(const GLshort* v) {
  texCoord<GLshort>(v[0], 0, 0, 1);
}
GLAPI void GLAPIENTRY glTexCoord2dv(const GLdouble* v) {
  texCoord(v[0], v[1], 0.0, 1.0);
}
GLAPI void GLAPIENTRY glTexCoord2fv(const GLfloat* v) {
  texCoord(v[0], v[1], 0.0f, 1.0f);
}
GLAPI void GLAPIENTRY glTexCoord2iv(const GLint* v) {
  texCoord(v[0], v[1], 0, 1);
}
GLAPI void GLAPIENTRY glTexCoord2sv(const GLshort* v) {
  texCoord<GLshort>(v[0], v[1], 0, 1);
}
GLAPI void GLAPIENTRY glTexCoord3dv(const GLdouble* v) {
  texCoord(v[0], v[1], v[2], 1.0);
}
GLAPI void GLAPIENTRY glTexCoord3fv(const GLfloat* v) {
  texCoord(v[0], v[1], v[2], 1.0f);
}
GLAPI void GLAPIENTRY glTexCoord3iv(const GLint* v) {
  texCoord(v[0], v[1], v[2], 1);
}
GLAPI void GLAPIENTRY glTexCoord3sv(const GLshort* v) {
  texCoord<GLshort>(v[0], v[1], v[2], 1);
}
GLAPI void GLAPIENTRY glTexCoord4dv(const GLdouble* v) {
  texCoord(v[0], v[1], v[2], v[3]);
}
GLAPI void GLAPIENTRY glTexCoord4fv(const GLfloat* v) {
  texCoord(v[0], v[1], v[2], v[3]);
}
GLAPI void GLAPIENTRY glTexCoord4iv(const GLint* v) {
  texCoord(v[0], v[1], v[2], v[3]);
}
GLAPI void GLAPIENTRY glTexCoord4sv(const GLshort* v) {
  texCoord(v[0], v[1], v[2], v[3]);
}

// --- glMultiTexCoord (GL 1.3) ---------------------------------------------------
GLAPI void GLAPIENTRY glMultiTexCoord1d(GLenum u, GLdouble s) {
  multiTexCoord(u, s, 0.0, 0.0, 1.0);
}
GLAPI void GLAPIENTRY glMultiTexCoord1f(GLenum u, GLfloat s) {
  multiTexCoord(u, s, 0.0f, 0.0f, 1.0f);
}
GLAPI void GLAPIENTRY glMultiTexCoord1i(GLenum u, GLint s) {
  multiTexCoord(u, s, 0, 0, 1);
}
GLAPI void GLAPIENTRY glMultiTexCoord1s(GLenum u, GLshort s) {
  multiTexCoord<GLshort>(u, s, 0, 0, 1);
}
GLAPI void GLAPIENTRY glMultiTexCoord2d(GLenum u, GLdouble s, GLdouble t) {
  multiTexCoord(u, s, t, 0.0, 1.0);
}
GLAPI void GLAPIENTRY glMultiTexCoord2f(GLenum u, GLfloat s, GLfloat t) {
  multiTexCoord(u, s, t, 0.0f, 1.0f);
}
GLAPI void GLAPIENTRY glMultiTexCoord2i(GLenum u, GLint s, GLint t) {
  multiTexCoord(u, s, t, 0, 1);
}
GLAPI void GLAPIENTRY glMultiTexCoord2s(GLenum u, GLshort s, GLshort t) {
  multiTexCoord<GLshort>(u, s, t, 0, 1);
}
GLAPI void GLAPIENTRY glMultiTexCoord3d(GLenum u, GLdouble s, GLdouble t, GLdouble r) {
  multiTexCoord(u, s, t, r, 1.0);
}
GLAPI void GLAPIENTRY glMultiTexCoord3f(GLenum u, GLfloat s, GLfloat t, GLfloat r) {
  multiTexCoord(u, s, t, r, 1.0f);
}
GLAPI void GLAPIENTRY glMultiTexCoord3i(GLenum u, GLint s, GLint t, GLint r) {
  multiTexCoord(u, s, t, r, 1);
}
GLAPI void GLAPIENTRY glMultiTexCoord3s(GLenum u, GLshort s, GLshort t, GLshort r) {
  multiTexCoord<GLshort>(u, s, t, r, 1);
}
GLAPI void GLAPIENTRY glMultiTexCoord4d(GLenum u, GLdouble s, GLdouble t, GLdouble r, GLdouble q) {
  multiTexCoord(u, s, t, r, q);
}
GLAPI void GLAPIENTRY glMultiTexCoord4f(GLenum u, GLfloat s, GLfloat t, GLfloat r, GLfloat q) {
  multiTexCoord(u, s, t, r, q);
}
GLAPI void GLAPIENTRY glMultiTexCoord4i(GLenum u, GLint s, GLint t, GLint r, GLint q) {
  multiTexCoord(u, s, t, r, q);
}
GLAPI void GLAPIENTRY glMultiTexCoord4s(GLenum u, GLshort s, GLshort t, GLshort r, GLshort q) {
  multiTexCoord(u, s, t, r, q);
}
GLAPI void GLAPIENTRY glMultiTexCoord1dv(GLenum u, const GLdouble* v) {
  multiTexCoord(u, v[0], 0.0, 0.0, 1.0);
}
GLAPI void GLAPIENTRY glMultiTexCoord1fv(GLenum u, const GLfloat* v) {
  multiTexCoord(u, v[0], 0.0f, 0.0f, 1.0f);
}
GLAPI void GLAPIENTRY glMultiTexCoord1iv(GLenum u, const GLint* v) {
  multiTexCoord(u, v[0], 0, 0, 1);
}
GLAPI void GLAPIENTRY glMultiTexCoord1sv(GLenum u, const GLshort* v) {
  multiTexCoord<GLshort>(u, v[0], 0, 0, 1);
}
GLAPI void GLAPIENTRY glMultiTexCoord2dv(GLenum u, const GLdouble* v) {
  multiTexCoord(u, v[0], v[1], 0.0, 1.0);
}
GLAPI void GLAPIENTRY glMultiTexCoord2fv(GLenum u, const GLfloat* v) {
  multiTexCoord(u, v[0], v[1], 0.0f, 1.0f);
}
GLAPI void GLAPIENTRY glMultiTexCoord2iv(GLenum u, const GLint* v) {
  multiTexCoord(u, v[0], v[1], 0, 1);
}
GLAPI void GLAPIENTRY glMultiTexCoord2sv(GLenum u, const GLshort* v) {
  multiTexCoord<GLshort>(u, v[0], v[1], 0, 1);
}
GLAPI void GLAPIENTRY glMultiTexCoord3dv(GLenum u, const GLdouble* v) {
  multiTexCoord(u, v[0], v[1], v[2], 1.0);
}
GLAPI void GLAPIENTRY glMultiTexCoord3fv(GLenum u, const GLfloat* v) {
  multiTexCoord(u, v[0], v[1], v[2], 1.0f);
}
GLAPI void GLAPIENTRY glMultiTexCoord3iv(GLenum u, const GLint* v) {
  multiTexCoord(u, v[0], v[1], v[2], 1);
}
GLAPI void GLAPIENTRY glMultiTexCoord3sv(GLenum u, const GLshort* v) {
  multiTexCoord<GLshort>(u, v[0], v[1], v[2], 1);
}
GLAPI void GLAPIENTRY glMultiTexCoord4dv(GLenum u, const GLdouble* v) {
  multiTexCoord(u, v[0], v[1], v[2], v[3]);
}
GLAPI void GLAPIENTRY glMultiTexCoord4fv(GLenum u, const GLfloat* v) {
  multiTexCoord(u, v[0], v[1], v[2], v[3]);
}
GLAPI void GLAPIENTRY glMultiTexCoord4iv(GLenum u, const GLint* v) {
  multiTexCoord(u, v[0], v[1], v[2], v[3]);
}
GLAPI void GLAPIENTRY glMultiTexCoord4sv(GLenum u, const GLshort* v) {
  multiTexCoord(u, v[0], v[1], v[2], v[3]);
}

// --- glEdgeFlag, glIndex, glRect ---------------------------------------------------
GLAPI void GLAPIENTRY glEdgeFlag(GLboolean flag) {
  api::listed<state::edgeFlag>(flag != GL_FALSE);
}
GLAPI void GLAPIENTRY glEdgeFlagv(const GLboolean* flag) {
  api::listed<state::edgeFlag>(*flag != GL_FALSE);
}

GLAPI void GLAPIENTRY glIndexd(GLdouble c) {
  setIndex(c);
}
GLAPI void GLAPIENTRY glIndexf(GLfloat c) {
  setIndex(c);
}
GLAPI void GLAPIENTRY glIndexi(GLint c) {
  setIndex(c);
}
GLAPI void GLAPIENTRY glIndexs(GLshort c) {
  setIndex(c);
}
GLAPI void GLAPIENTRY glIndexub(GLubyte c) {
  setIndex(c);
}
GLAPI void GLAPIENTRY glIndexdv(const GLdouble* c) {
  setIndex(*c);
}
GLAPI void GLAPIENTRY glIndexfv(const GLfloat* c) {
  setIndex(*c);
}
GLAPI void GLAPIENTRY glIndexiv(const GLint* c) {
  setIndex(*c);
}
GLAPI void GLAPIENTRY glIndexsv(const GLshort* c) {
  setIndex(*c);
}
GLAPI void GLAPIENTRY glIndexubv(const GLubyte* c) {
  setIndex(*c);
}

GLAPI void GLAPIENTRY glRectd(GLdouble x1, GLdouble y1, GLdouble x2, GLdouble y2) {
  rect(x1, y1, x2, y2);
}
GLAPI void GLAPIENTRY glRectf(GLfloat x1, GLfloat y1, GLfloat x2, GLfloat y2) {
  rect(x1, y1, x2, y2);
}
GLAPI void GLAPIENTRY glRecti(GLint x1, GLint y1, GLint x2, GLint y2) {
  rect(x1, y1, x2, y2);
}
GLAPI void GLAPIENTRY glRects(GLshort x1, GLshort y1, GLshort x2, GLshort y2) {
  rect(x1, y1, x2, y2);
}
GLAPI void GLAPIENTRY glRectdv(const GLdouble* a, const GLdouble* b) {
  rect(a[0], a[1], b[0], b[1]);
}
GLAPI void GLAPIENTRY glRectfv(const GLfloat* a, const GLfloat* b) {
  rect(a[0], a[1], b[0], b[1]);
}
GLAPI void GLAPIENTRY glRectiv(const GLint* a, const GLint* b) {
  rect(a[0], a[1], b[0], b[1]);
}
GLAPI void GLAPIENTRY glRectsv(const GLshort* a, const GLshort* b) {
  rect(a[0], a[1], b[0], b[1]);
}

}  // extern "C"
