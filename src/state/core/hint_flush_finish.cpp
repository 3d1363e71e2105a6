#include "state/core/hint_flush_finish.hpp"

#include "state/core/gl_checks.hpp"

namespace softgl::state {

void hint(Context& ctx, GLenum target, GLenum mode) {
  if (rejectInsideBeginEnd(ctx)) return;
  if (mode != GL_FASTEST && mode != GL_NICEST && mode != GL_DONT_CARE)
    return ctx.setError(GL_INVALID_ENUM);
  HintState& h = ctx.hints;
  switch (target) {
    case GL_PERSPECTIVE_CORRECTION_HINT:
      h.perspectiveCorrection = mode;
      ctx.dirty |= kDirtyPrimitive;
      return;
    case GL_POINT_SMOOTH_HINT:
      h.pointSmooth = mode;
      return;
    case GL_LINE_SMOOTH_HINT:
      h.lineSmooth = mode;
      return;
    case GL_POLYGON_SMOOTH_HINT:
      h.polygonSmooth = mode;
      ctx.dirty |= kDirtyPrimitive;  // chooses exact or separable coverage
      return;
    case GL_FOG_HINT:  // chooses per-vertex or per-fragment fog
      h.fog = mode;
      ctx.dirty |= kDirtyFragment;
      return;
    case GL_TEXTURE_COMPRESSION_HINT:
      h.textureCompression = mode;
      return;
    case GL_GENERATE_MIPMAP_HINT:
      h.generateMipmap = mode;
      return;
    default:
      return ctx.setError(GL_INVALID_ENUM);
  }
}

// Every command is carried out before it returns: glEnd and glClear write
// the framebuffer (the OSMesa user's memory) synchronously, so there is
// nothing queued to submit or wait for; the platform may still present.
void flush(Context& ctx) {
  if (rejectInsideBeginEnd(ctx)) return;
  if (ctx.onFlush) ctx.onFlush(ctx, ctx.flushOwner);
}
void finish(Context& ctx) {
  if (rejectInsideBeginEnd(ctx)) return;
  if (ctx.onFlush) ctx.onFlush(ctx, ctx.flushOwner);
}

}  // namespace softgl::state
