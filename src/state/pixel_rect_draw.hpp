#pragma once
// What glDrawPixels, glCopyPixels and glBitmap share: the fragment the raster
// position gives every pixel-rectangle fragment, and the plan they draw with.
#include "raster/pixel_rect.hpp"
#include "state/context.hpp"

namespace softgl::state {

// z, colour, secondary colour, fog coordinate (the raster distance) and
// texture coordinates of the current raster position (GL 1.5 §3.6.5).
raster::Vertex rasterFragment(const RasterPosition& rp);

// The final conversion of colour groups (§3.6.5): clamped to [0,1], NaN to 0.
void clampColors(float* rgba, std::size_t pixels);

// Validates and draws d from src through the rasterizer (nothing without a
// drawable).
void drawPixelRect(Context& ctx, const raster::PixelRectDraw& d, raster::PixelRectSource& src);

}  // namespace softgl::state
