#pragma once
// What glDrawPixels, glCopyPixels and glBitmap share: the fragment the raster
// position gives every pixel-rectangle fragment, and the plan they draw with.
#include "raster/pixel_rect.hpp"
#include "state/core/context.hpp"

namespace softgl::state {

// z, colour, secondary colour, fog coordinate (the raster distance) and
// texture coordinates of the current raster position (GL 1.5 §3.6.5).
raster::Vertex rasterFragment(const RasterPosition& rp);

// The final conversion of colour groups (§3.6.5): clamped to [0,1], NaN to 0.
void clampColors(float* rgba, std::size_t pixels);

// What a pixel-rectangle command does outside GL_RENDER (GL 1.5 §5.2, §5.3):
// in GL_FEEDBACK it writes `token` (GL_BITMAP_TOKEN, GL_DRAW_PIXEL_TOKEN or
// GL_COPY_PIXEL_TOKEN) and the raster position's vertex; in GL_SELECT nothing
// (glRasterPos already made the hit). True when the command is to draw. Call
// it after the errors and once the raster position is known to be valid.
bool drawsPixelRect(Context& ctx, GLenum token);

// Validates and draws d from src through the rasterizer (nothing without a
// drawable).
void drawPixelRect(Context& ctx, const raster::PixelRectDraw& d, raster::PixelRectSource& src);

}  // namespace softgl::state
