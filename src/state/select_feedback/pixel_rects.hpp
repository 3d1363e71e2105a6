#pragma once
// What the pixel-rectangle commands need from selection and feedback.
//
// - GL_RENDER is the only mode that produces fragments: glBitmap,
//   glDrawPixels and glCopyPixels draw only when rendersFragments() holds.
// - In GL_FEEDBACK they write their token (GL_BITMAP_TOKEN,
//   GL_DRAW_PIXEL_TOKEN or GL_COPY_PIXEL_TOKEN) and the current raster
//   position when it is valid: feedbackPixelToken().
// - In GL_SELECT a glRasterPos / glWindowPos whose result is valid records a
//   hit at its window z: selectRasterPosHit().
#include "raster/vertex.hpp"
#include "state/core/context.hpp"

namespace softgl::state {

inline bool rendersFragments(const Context& ctx) {
  return ctx.selectFeedback.renderMode == GL_RENDER;
}

// `rasterPos` holds the raster position as a window-space vertex: x, y, z,
// invW (1 / clip w), colour in the colour slots, unit 0's texture coordinates
// in kTexCoord0..+3. Does nothing outside GL_FEEDBACK.
void feedbackPixelToken(Context& ctx, GLenum token, const raster::Vertex& rasterPos);

// Does nothing outside GL_SELECT.
void selectRasterPosHit(Context& ctx, float windowZ);

}  // namespace softgl::state
