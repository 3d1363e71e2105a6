// glAccum (GL 1.5 §4.2.4): errors, then the whole-buffer operation over the
// framebuffer (or the scissor box) in raster/accum.cpp.
#include <algorithm>
#include <cmath>
#include <optional>

#include "raster/accum.hpp"
#include "state/select_feedback/pixel_rects.hpp"
#include "state/fragment/operations.hpp"
#include "state/core/gl_checks.hpp"
#include "state/core/validate.hpp"

namespace softgl::state {
namespace {

std::optional<raster::AccumOp> accumOpOf(GLenum op) {
  switch (op) {
    case GL_ACCUM:
      return raster::AccumOp::Accum;
    case GL_LOAD:
      return raster::AccumOp::Load;
    case GL_RETURN:
      return raster::AccumOp::Return;
    case GL_MULT:
      return raster::AccumOp::Mult;
    case GL_ADD:
      return raster::AccumOp::Add;
    default:
      return std::nullopt;
  }
}

}  // namespace

void accum(Context& ctx, GLenum op, float value) {
  if (rejectInsideBeginEnd(ctx)) return;
  const std::optional<raster::AccumOp> o = accumOpOf(op);
  if (!o) return ctx.setError(GL_INVALID_ENUM);
  raster::Framebuffer* fb = ctx.framebuffer;
  const int bits = fb ? fb->accum.bits : ctx.config.accumBits;
  if (bits <= 0) return ctx.setError(GL_INVALID_OPERATION);
  // GLX 1.4 §3.3.7: accumulation is not allowed unless the read drawable is
  // the draw drawable (Mesa: GL_INVALID_OPERATION too).
  if (ctx.readFramebuffer && ctx.readFramebuffer != fb) return ctx.setError(GL_INVALID_OPERATION);
  if (!fb || !rendersFragments(ctx)) return;  // no buffer changes while selecting (§5.2, §5.3)
  raster::AccumRequest req;
  req.op = *o;
  req.value = std::isnan(value) ? 0.0f : value;
  req.readBack = fb->readBack;
  req.drawBuffers = drawBuffersOf(ctx);
  req.colorMask = ctx.colorBuffer.colorMask;
  int x0 = 0, y0 = 0, x1 = std::max(fb->width(), 0), y1 = std::max(fb->height(), 0);
  if (ctx.scissor.enabled) {
    const ScissorState& s = ctx.scissor;
    x0 = std::max(x0, s.x);
    y0 = std::max(y0, s.y);
    x1 = static_cast<int>(std::min<int64_t>(x1, int64_t{s.x} + s.width));
    y1 = static_cast<int>(std::min<int64_t>(y1, int64_t{s.y} + s.height));
  }
  req.rect = {x0, y0, std::max(x1 - x0, 0), std::max(y1 - y0, 0)};
  raster::accumulate(*fb, req);
}

}  // namespace softgl::state
