#include "state/rasterization/points_lines_polygons.hpp"

#include <algorithm>

#include "state/core/gl_checks.hpp"

namespace softgl::state {

void pointSize(Context& ctx, float size) {
  if (rejectInsideBeginEnd(ctx)) return;
  if (!(size > 0.0f)) return ctx.setError(GL_INVALID_VALUE);
  ctx.point.size = size;
  ctx.dirty |= kDirtyPrimitive;
}

void lineWidth(Context& ctx, float width) {
  if (rejectInsideBeginEnd(ctx)) return;
  if (!(width > 0.0f)) return ctx.setError(GL_INVALID_VALUE);
  ctx.line.width = width;
  ctx.dirty |= kDirtyPrimitive;
}

void lineStipple(Context& ctx, GLint factor, GLushort pattern) {
  if (rejectInsideBeginEnd(ctx)) return;
  ctx.line.stippleFactor = std::clamp(factor, 1, 256);
  ctx.line.stipplePattern = pattern;
  ctx.dirty |= kDirtyPrimitive;
}

void polygonMode(Context& ctx, GLenum face, GLenum mode) {
  if (rejectInsideBeginEnd(ctx)) return;
  if (face != GL_FRONT && face != GL_BACK && face != GL_FRONT_AND_BACK)
    return ctx.setError(GL_INVALID_ENUM);
  if (mode != GL_POINT && mode != GL_LINE && mode != GL_FILL) return ctx.setError(GL_INVALID_ENUM);
  if (face != GL_BACK) ctx.polygon.modeFront = mode;
  if (face != GL_FRONT) ctx.polygon.modeBack = mode;
  ctx.dirty |= kDirtyPrimitive;
}

void polygonOffset(Context& ctx, float factor, float units) {
  if (rejectInsideBeginEnd(ctx)) return;
  ctx.polygon.offsetFactor = factor;
  ctx.polygon.offsetUnits = units;
  ctx.dirty |= kDirtyPrimitive;
}

void cullFace(Context& ctx, GLenum mode) {
  if (rejectInsideBeginEnd(ctx)) return;
  if (mode != GL_FRONT && mode != GL_BACK && mode != GL_FRONT_AND_BACK)
    return ctx.setError(GL_INVALID_ENUM);
  ctx.polygon.cullFace = mode;
  ctx.dirty |= kDirtyPrimitive;
}

void frontFace(Context& ctx, GLenum mode) {
  if (rejectInsideBeginEnd(ctx)) return;
  if (mode != GL_CW && mode != GL_CCW) return ctx.setError(GL_INVALID_ENUM);
  ctx.polygon.frontFace = mode;
  ctx.dirty |= kDirtyPrimitive;
}

// GL 1.5 §3.6.4 for GL_BITMAP data: a row is ceil(l / 8) bytes padded to the
// alignment; skipPixels is a bit offset into each row, lsbFirst flips the
// order of the bits within a byte.
StippleBytes unpackBitmap32(const PixelStore& unpack, const GLubyte* data) {
  StippleBytes out{};
  if (!data) return out;
  const int rowPixels = unpack.rowLength > 0 ? unpack.rowLength : 32;
  const int align = std::max(unpack.alignment, 1);
  const long rowBytes = ((rowPixels + 7) / 8 + align - 1) / align * align;
  for (int y = 0; y < 32; ++y) {
    const GLubyte* row = data + static_cast<long>(y + unpack.skipRows) * rowBytes;
    for (int x = 0; x < 32; ++x) {
      const int bit = x + unpack.skipPixels;
      const int shift = unpack.lsbFirst ? (bit & 7) : 7 - (bit & 7);
      if ((row[bit >> 3] >> shift) & 1)
        out[static_cast<size_t>(y * 4 + x / 8)] |= static_cast<uint8_t>(0x80u >> (x & 7));
    }
  }
  return out;
}

StippleBytes unpackPolygonStipple(Context& ctx, const GLubyte* mask) {
  return unpackBitmap32(ctx.pixelStore.unpack, mask);
}

void polygonStipple(Context& ctx, const StippleBytes& pattern) {
  if (rejectInsideBeginEnd(ctx)) return;
  ctx.polygon.stipple = pattern;
  ctx.dirty |= kDirtyPrimitive;
}

}  // namespace softgl::state
