#pragma once
// Lighting parameters (GL 1.5 §2.14): glLight, glLightModel, glMaterial,
// glColorMaterial, glShadeModel. Vector forms take up to four values; the
// entry point copies as many as paramCount() says for the pname.
#include <array>

#include "state/core/context.hpp"

namespace softgl::state {

using Params4f = std::array<float, 4>;
using Params4i = std::array<GLint, 4>;

// Number of values a vector form reads for pname (0 for an unknown pname).
int lightParamCount(GLenum pname);
int lightModelParamCount(GLenum pname);
int materialParamCount(GLenum pname);

void lightf(Context& ctx, GLenum light, GLenum pname, float param);
void lighti(Context& ctx, GLenum light, GLenum pname, GLint param);
void lightfv(Context& ctx, GLenum light, GLenum pname, const Params4f& params);
void lightiv(Context& ctx, GLenum light, GLenum pname, const Params4i& params);

void lightModelf(Context& ctx, GLenum pname, float param);
void lightModeli(Context& ctx, GLenum pname, GLint param);
void lightModelfv(Context& ctx, GLenum pname, const Params4f& params);
void lightModeliv(Context& ctx, GLenum pname, const Params4i& params);

// Allowed between Begin and End: the change then applies from the next vertex.
void materialf(Context& ctx, GLenum face, GLenum pname, float param);
void materiali(Context& ctx, GLenum face, GLenum pname, GLint param);
void materialfv(Context& ctx, GLenum face, GLenum pname, const Params4f& params);
void materialiv(Context& ctx, GLenum face, GLenum pname, const Params4i& params);

void colorMaterial(Context& ctx, GLenum face, GLenum mode);
void shadeModel(Context& ctx, GLenum mode);

// With GL_COLOR_MATERIAL enabled the current colour is copied into the
// tracked material parameters (at glColor, glEnable and glColorMaterial).
void applyColorMaterial(Context& ctx);

}  // namespace softgl::state
