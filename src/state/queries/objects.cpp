// glGetClipPlane and glGetPolygonStipple (GL 1.5 §6.1.3, §6.1.5).
#include "raster/pixel_pack.hpp"
#include "state/core/gl_checks.hpp"
#include "state/queries/commands.hpp"

namespace softgl::state {

void getClipPlane(Context& ctx, GLenum plane, GLdouble* equation) {
  if (rejectInsideBeginEnd(ctx)) return;
  if (plane < GL_CLIP_PLANE0 || plane >= GL_CLIP_PLANE0 + static_cast<GLenum>(kMaxClipPlanes))
    return ctx.setError(GL_INVALID_ENUM);
  if (!equation) return;
  const glm::dvec4& p = ctx.transform.clipPlaneEye[plane - GL_CLIP_PLANE0];  // eye coordinates
  for (int i = 0; i < 4; ++i) equation[i] = p[i];
}

void getPolygonStipple(Context& ctx, GLubyte* mask) {
  if (rejectInsideBeginEnd(ctx)) return;
  if (!mask) return;
  const PixelStore& p = ctx.pixelStore.pack;
  const raster::PackLayout layout{p.alignment, p.rowLength, p.skipPixels,
                                  p.skipRows,  p.swapBytes, p.lsbFirst};
  // The stored pattern: 32 rows of 4 bytes, bottom row first, MSB = x 0.
  raster::packBitmap(ctx.polygon.stipple.data(), 32, 32, 4, layout, mask);
}

}  // namespace softgl::state
