// Implementation-dependent values and the framebuffer's (GL 1.5 tables
// 6.26-6.28).
#include "state/queries/value.hpp"

namespace softgl::state {

namespace {

// GL_MAX_ELEMENTS_VERTICES / INDICES only advise glDrawRangeElements callers;
// any size works, this is the batch size we handle without growing buffers.
constexpr int kRecommendedElements = 4096;

QueryValue pair(QueryKind kind, double a, double b) {
  return makeValue(kind, {a, b});
}

// Bits of the bound drawable; without one, what the context was created for.
int depthBits(const Context& ctx) {
  return ctx.framebuffer ? ctx.framebuffer->depth.bits : ctx.config.depthBits;
}
int stencilBits(const Context& ctx) {
  return ctx.framebuffer ? ctx.framebuffer->stencil.bits : ctx.config.stencilBits;
}
int accumBits(const Context& ctx) {
  return ctx.framebuffer ? ctx.framebuffer->accum.bits : ctx.config.accumBits;
}

}  // namespace

QueryResult queryLimits(Context& ctx, GLenum pname) {
  const raster::ColorBuffer* cb = ctx.framebuffer ? &ctx.framebuffer->color : nullptr;
  switch (pname) {
    case GL_MAX_LIGHTS:
      return integer(kMaxLights);
    case GL_MAX_CLIP_PLANES:
      return integer(kMaxClipPlanes);
    case GL_MAX_MODELVIEW_STACK_DEPTH:
      return integer(kMaxModelviewStackDepth);
    case GL_MAX_PROJECTION_STACK_DEPTH:
      return integer(kMaxProjectionStackDepth);
    case GL_MAX_TEXTURE_STACK_DEPTH:
      return integer(kMaxTextureStackDepth);
    case GL_MAX_TEXTURE_UNITS:
      return integer(kMaxTextureUnits);
    case GL_MAX_LIST_NESTING:
      return integer(kMaxListNesting);
    case GL_MAX_ATTRIB_STACK_DEPTH:
      return integer(kMaxAttribStackDepth);
    case GL_MAX_VIEWPORT_DIMS:
      return pair(QueryKind::Integer, kMaxViewportDim, kMaxViewportDim);
    case GL_SUBPIXEL_BITS:
      return integer(8);  // the rasterizer's fixed-point edge precision
    case GL_MAX_ELEMENTS_VERTICES:
    case GL_MAX_ELEMENTS_INDICES:
      return integer(kRecommendedElements);

    // Smooth and aliased sizes share one range (GL_SMOOTH_POINT_SIZE_RANGE is
    // GL_POINT_SIZE_RANGE's GL 1.2 name).
    case GL_POINT_SIZE_RANGE:
    case GL_ALIASED_POINT_SIZE_RANGE:
      return pair(QueryKind::Float, kMinPointSize, kMaxPointSize);
    case GL_POINT_SIZE_GRANULARITY:
      return real(kPointSizeGranularity);
    case GL_LINE_WIDTH_RANGE:
    case GL_ALIASED_LINE_WIDTH_RANGE:
      return pair(QueryKind::Float, kMinLineWidth, kMaxLineWidth);
    case GL_LINE_WIDTH_GRANULARITY:
      return real(kLineWidthGranularity);

    case GL_RGBA_MODE:
      return boolean(true);
    case GL_INDEX_MODE:
      return boolean(false);
    case GL_DOUBLEBUFFER:
      return boolean(ctx.config.doubleBuffer);
    case GL_STEREO:
      return boolean(false);
    case GL_AUX_BUFFERS:
      return integer(0);
    case GL_INDEX_BITS:
      return integer(0);
    case GL_RED_BITS:
      return integer(cb ? cb->redBits() : 0);
    case GL_GREEN_BITS:
      return integer(cb ? cb->greenBits() : 0);
    case GL_BLUE_BITS:
      return integer(cb ? cb->blueBits() : 0);
    case GL_ALPHA_BITS:
      return integer(cb ? cb->alphaBits() : 0);
    case GL_DEPTH_BITS:
      return integer(depthBits(ctx));
    case GL_STENCIL_BITS:
      return integer(stencilBits(ctx));
    case GL_ACCUM_RED_BITS:
    case GL_ACCUM_GREEN_BITS:
    case GL_ACCUM_BLUE_BITS:
    case GL_ACCUM_ALPHA_BITS:
      return integer(accumBits(ctx));
    default:
      return std::nullopt;
  }
}

}  // namespace softgl::state
