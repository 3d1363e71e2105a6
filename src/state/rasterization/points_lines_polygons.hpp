#pragma once
// Rasterization state (GL 1.5 §3.3-3.5): points, lines, polygons and facing.
#include <array>

#include "state/core/context.hpp"

namespace softgl::state {

using StippleBytes = std::array<uint8_t, 128>;  // 32 rows x 4 bytes, bottom row first

void pointSize(Context& ctx, float size);
void lineWidth(Context& ctx, float width);
void lineStipple(Context& ctx, GLint factor, GLushort pattern);
void polygonMode(Context& ctx, GLenum face, GLenum mode);
void polygonOffset(Context& ctx, float factor, float units);
void cullFace(Context& ctx, GLenum mode);
void frontFace(Context& ctx, GLenum mode);

// glPolygonStipple: the entry point unpacks the user's bitmap with
// unpackPolygonStipple at call (or compile) time, as GL requires, into the
// canonical form: each row's first byte holds x 0..7, MSB = x 0.
StippleBytes unpackPolygonStipple(Context& ctx, const GLubyte* mask);
void polygonStipple(Context& ctx, const StippleBytes& pattern);

// Reads a 32x32 bitmap (GL_COLOR_INDEX/GL_BITMAP data) from client memory
// with the given unpack state.
StippleBytes unpackBitmap32(const PixelStore& unpack, const GLubyte* data);

}  // namespace softgl::state
