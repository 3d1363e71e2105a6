// glSecondaryColor3* and glFogCoord* (GL 1.4, GL 1.5 §2.7): current
// attributes, legal between Begin and End and compiled into display lists.

#include "api/dispatch.hpp"
#include "state/core/int_conversion.hpp"
#include "state/vertex/immediate_input.hpp"

using namespace softgl;

namespace {

using state::normalizeComponent;  // colours and normals (table 2.6)

// Secondary colours map integers like colours (table 2.6).
template <typename T>
void secondary(T r, T g, T b) {
  api::listed<state::secondaryColor>(normalizeComponent(r), normalizeComponent(g),
                                     normalizeComponent(b));
}

}  // namespace

extern "C" {

GLAPI void GLAPIENTRY glSecondaryColor3b(GLbyte r, GLbyte g, GLbyte b) {
  secondary(r, g, b);
}
GLAPI void GLAPIENTRY glSecondaryColor3bv(const GLbyte* v) {
  if (v) secondary(v[0], v[1], v[2]);
}
GLAPI void GLAPIENTRY glSecondaryColor3d(GLdouble r, GLdouble g, GLdouble b) {
  secondary(r, g, b);
}
GLAPI void GLAPIENTRY glSecondaryColor3dv(const GLdouble* v) {
  if (v) secondary(v[0], v[1], v[2]);
}
GLAPI void GLAPIENTRY glSecondaryColor3f(GLfloat r, GLfloat g, GLfloat b) {
  secondary(r, g, b);
}
GLAPI void GLAPIENTRY glSecondaryColor3fv(const GLfloat* v) {
  if (v) secondary(v[0], v[1], v[2]);
}
GLAPI void GLAPIENTRY glSecondaryColor3i(GLint r, GLint g, GLint b) {
  secondary(r, g, b);
}
GLAPI void GLAPIENTRY glSecondaryColor3iv(const GLint* v) {
  if (v) secondary(v[0], v[1], v[2]);
}
GLAPI void GLAPIENTRY glSecondaryColor3s(GLshort r, GLshort g, GLshort b) {
  secondary(r, g, b);
}
GLAPI void GLAPIENTRY glSecondaryColor3sv(const GLshort* v) {
  if (v) secondary(v[0], v[1], v[2]);
}
GLAPI void GLAPIENTRY glSecondaryColor3ub(GLubyte r, GLubyte g, GLubyte b) {
  secondary(r, g, b);
}
GLAPI void GLAPIENTRY glSecondaryColor3ubv(const GLubyte* v) {
  if (v) secondary(v[0], v[1], v[2]);
}
GLAPI void GLAPIENTRY glSecondaryColor3ui(GLuint r, GLuint g, GLuint b) {
  secondary(r, g, b);
}
GLAPI void GLAPIENTRY glSecondaryColor3uiv(const GLuint* v) {
  if (v) secondary(v[0], v[1], v[2]);
}
GLAPI void GLAPIENTRY glSecondaryColor3us(GLushort r, GLushort g, GLushort b) {
  secondary(r, g, b);
}
GLAPI void GLAPIENTRY glSecondaryColor3usv(const GLushort* v) {
  if (v) secondary(v[0], v[1], v[2]);
}
GLAPI void GLAPIENTRY glFogCoordf(GLfloat c) {
  api::listed<state::fogCoord>(c);
}
GLAPI void GLAPIENTRY glFogCoordfv(const GLfloat* c) {
  if (c) api::listed<state::fogCoord>(*c);
}
GLAPI void GLAPIENTRY glFogCoordd(GLdouble c) {
  api::listed<state::fogCoord>(static_cast<float>(c));
}
GLAPI void GLAPIENTRY glFogCoorddv(const GLdouble* c) {
  if (c) api::listed<state::fogCoord>(static_cast<float>(*c));
}

}  // extern "C"
