#pragma once
// glDrawPixels, glCopyPixels and glBitmap (GL 1.5 §3.6.4-3.6.5, §3.7,
// §4.3.3): pixel rectangles at the raster position, as fragments.
#include "state/core/context.hpp"
#include "state/pixels/client_image.hpp"

namespace softgl::state {

void drawPixels(Context& ctx, GLsizei width, GLsizei height, GLenum format, GLenum type,
                const PixelImage& image);
void copyPixels(Context& ctx, GLint x, GLint y, GLsizei width, GLsizei height, GLenum type);
void bitmap(Context& ctx, GLsizei width, GLsizei height, GLfloat xorig, GLfloat yorig,
            GLfloat xmove, GLfloat ymove, const PixelImage& image);

}  // namespace softgl::state
