#include <algorithm>

#include "state/core/context.hpp"
#include "state/fragment/framebuffer_control.hpp"

namespace softgl::state {

void bindReadFramebuffer(Context& ctx, raster::Framebuffer* fb) {
  ctx.readFramebuffer = fb == ctx.framebuffer ? nullptr : fb;
  syncReadBuffer(ctx);
}

void bindFramebuffer(Context& ctx, raster::Framebuffer* fb) {
  ctx.framebuffer = fb;
  ctx.readFramebuffer = nullptr;
  ctx.dirty |= kDirtyFramebuffer;
  syncReadBuffer(ctx);
  if (!fb || ctx.viewportInitialized) return;
  ctx.viewportInitialized = true;
  ctx.viewport.x = ctx.viewport.y = 0;
  ctx.viewport.width = std::min(fb->width(), kMaxViewportDim);
  ctx.viewport.height = std::min(fb->height(), kMaxViewportDim);
  ctx.scissor.x = ctx.scissor.y = 0;
  ctx.scissor.width = fb->width();
  ctx.scissor.height = fb->height();
  ctx.dirty |= kDirtyViewport | kDirtyFragment | kDirtyTransform;
}

}  // namespace softgl::state
