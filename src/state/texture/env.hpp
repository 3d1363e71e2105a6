#pragma once
// glTexEnv*/glGetTexEnv* (GL 1.5 §3.13, table 3.22-3.24) and glTexGen*/glGetTexGen*
// (§2.11.4) on the active texture unit.
#include <array>

#include "state/core/context.hpp"

namespace softgl::state {

using TexParams4f = std::array<float, 4>;
using TexParams4i = std::array<GLint, 4>;
using TexParams4d = std::array<double, 4>;

int texEnvParamCount(GLenum pname);  // 4 for GL_TEXTURE_ENV_COLOR, else 1
void texEnvf(Context& ctx, GLenum target, GLenum pname, float param);
void texEnvi(Context& ctx, GLenum target, GLenum pname, GLint param);
void texEnvfv(Context& ctx, GLenum target, GLenum pname, const TexParams4f& params);
void texEnviv(Context& ctx, GLenum target, GLenum pname, const TexParams4i& params);
void getTexEnvfv(Context& ctx, GLenum target, GLenum pname, GLfloat* params);
void getTexEnviv(Context& ctx, GLenum target, GLenum pname, GLint* params);

int texGenParamCount(GLenum pname);  // 4 for the planes, else 1
void texGend(Context& ctx, GLenum coord, GLenum pname, double param);
void texGendv(Context& ctx, GLenum coord, GLenum pname, const TexParams4d& params);
void getTexGendv(Context& ctx, GLenum coord, GLenum pname, GLdouble* params);
void getTexGenfv(Context& ctx, GLenum coord, GLenum pname, GLfloat* params);
void getTexGeniv(Context& ctx, GLenum coord, GLenum pname, GLint* params);

}  // namespace softgl::state
