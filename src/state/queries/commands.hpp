#pragma once
// State queries (GL 1.5 §6): glGet{Boolean,Integer,Float,Double}v, glIsEnabled,
// glGetError, glGetString and the per-object queries. All are executed at
// once, never compiled, and raise GL_INVALID_OPERATION between Begin and End.
#include "state/core/context.hpp"

namespace softgl::state {

void getBooleanv(Context& ctx, GLenum pname, GLboolean* params);
void getIntegerv(Context& ctx, GLenum pname, GLint* params);
void getFloatv(Context& ctx, GLenum pname, GLfloat* params);
void getDoublev(Context& ctx, GLenum pname, GLdouble* params);

GLboolean isEnabledQuery(Context& ctx, GLenum cap);  // glIsEnabled
GLenum getError(Context& ctx);                       // returns and clears the flag
const GLubyte* getString(Context& ctx, GLenum name);

void getLightfv(Context& ctx, GLenum light, GLenum pname, GLfloat* params);
void getLightiv(Context& ctx, GLenum light, GLenum pname, GLint* params);
void getMaterialfv(Context& ctx, GLenum face, GLenum pname, GLfloat* params);
void getMaterialiv(Context& ctx, GLenum face, GLenum pname, GLint* params);
void getClipPlane(Context& ctx, GLenum plane, GLdouble* equation);
void getPolygonStipple(Context& ctx, GLubyte* mask);  // packed with the pack pixel-store state

}  // namespace softgl::state
