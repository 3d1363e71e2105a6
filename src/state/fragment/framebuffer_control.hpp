#pragma once
// Per-fragment and framebuffer state (GL 1.5 §4.1-4.2): scissor, depth test,
// masks, clear values, glClear and the draw/read buffer selection.
#include "state/core/context.hpp"

namespace softgl::state {

void scissor(Context& ctx, GLint x, GLint y, GLsizei width, GLsizei height);
void depthFunc(Context& ctx, GLenum func);
void depthMask(Context& ctx, bool flag);
void colorMask(Context& ctx, bool r, bool g, bool b, bool a);
void stencilMask(Context& ctx, GLuint mask);
void indexMask(Context& ctx, GLuint mask);  // stored only: contexts are RGBA

void clearColor(Context& ctx, float r, float g, float b, float a);
void clearDepth(Context& ctx, double depth);
void clearStencil(Context& ctx, GLint s);
void clearIndex(Context& ctx, float c);
void clearAccum(Context& ctx, float r, float g, float b, float a);
void clear(Context& ctx, GLbitfield mask);

void drawBuffer(Context& ctx, GLenum mode);
void readBuffer(Context& ctx, GLenum mode);
// Tells the bound framebuffer which colour buffer glReadBuffer chose (after a
// bind, glReadBuffer or glPopAttrib).
void syncReadBuffer(Context& ctx);

}  // namespace softgl::state
